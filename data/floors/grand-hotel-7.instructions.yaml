# Instructions on grand-hotel-7.map.yaml, each with its gold plan written by hand (data/floors/README.md).
# Register tags (careful, spoken, non-native, terse, polite, lowercase, typos) say how it is written;
# the others say what it contains. goal-only items carry the shortest plan to the room they name.
map: grand-hotel-7.map.yaml
instructions:
  - id: gh-01
    start: R-702
    instruction: "Step out of room 702 and turn right, so that the lounge is behind you. Walk down the corridor past the plant. A little further on there is a short hallway on your left that goes to the lifts; ignore it and keep going straight. After that hallway, count the doors on your left: the second one is room 709."
    plan: oor cf cf cf cf cf iol
    goal: R-709
    kinds: [careful, names, side-corridors, negation, ordinals]
  - id: gh-02
    start: R-724
    instruction: um so you come out of seven twenty four and go right and then just keep going straight it's uh the fifth door on your right seven thirty two
    plan: oor cf cf cf cf cf ior
    goal: R-732
    kinds: [spoken, names, ordinals, high-ordinals]
  - id: gh-03
    start: R-711
    instruction: "711: out L, R at the corner, 3rd door R"
    plan: ool cf rt cf cf cf ior
    goal: R-720
    kinds: [terse, turns, after-turn, ordinals]
  - id: gh-04
    start: R-710
    instruction: Could you please take these towels down to the laundry? Thank you!
    plan: ool cf rt cf iol
    goal: R-751
    kinds: [polite, goal-only, names]
  - id: gh-05
    start: R-713
    instruction: Go out from the room and make left. After the fire extinguisher, the next door on right side, you enter in it.
    plan: ool cf cf cf ior
    goal: R-722
    kinds: [non-native, landmarks, next]
  - id: gh-06
    start: R-726
    instruction: leave 726 to the right. skip the first three rooms on your left, yours is the fourth one
    plan: oor cf cf cf cf iol
    goal: R-729
    kinds: [lowercase, cardinals, ordinals]
  - id: gh-07
    start: R-738
    instruction: exit 738 and trun right, go thru the lounge at the end and its the secnod door on you're left
    plan: oor cf cf chr cf iol
    goal: R-703
    kinds: [typos, halls, after-turn, ordinals]
  - id: gh-08
    start: R-705
    instruction: Come out of 705 and turn right towards the lounge. Go through the lounge and take the third door on your right.
    plan: oor cf cf chl cf cf ior
    goal: R-735
    kinds: [halls, after-turn, ordinals]
  - id: gh-09
    start: R-716
    instruction: hi uh i need to get to the garden suite
    plan: oor cf cf cf cf rt cf cf cf ior
    goal: R-750
    kinds: [spoken, goal-only, names]
  - id: gh-10
    start: R-730
    instruction: 735 pls
    plan: oor cf cf rt cf cf cf iol
    goal: R-735
    kinds: [terse, polite, goal-only, names]
  - id: gh-11
    start: R-703
    instruction: would you mind showing me to the restrooms? thanks so much
    plan: oor cf chl iol
    goal: B-71
    kinds: [polite, lowercase, goal-only, names]
  - id: gh-12
    start: R-719
    instruction: Exit the room, go to left. Pass the Garden Suite, the room after it on same side is 728, go inside.
    plan: ool cf cf cf ior
    goal: R-728
    kinds: [non-native, named-anchor, next, names]
  - id: gh-13
    start: R-704
    instruction: Come out of room 704 and turn right. You'll walk past the hallway to the lifts on your left; don't go down there. Just after it, on the left, you'll see room 707. Keep going, because the room you want is the second door on the left after 707, which is room 711, just before the corner.
    plan: oor cf cf cf cf cf iol
    goal: R-711
    kinds: [careful, named-anchor, ordinals, names, side-corridors, negation, last]
  - id: gh-14
    start: R-715
    instruction: go straight across the hall from 715 into room 720
    plan: oio
    goal: R-720
    kinds: [lowercase, across, simple, names]
  - id: gh-15
    start: R-706
    instruction: Could you please come out of 706 to the right and walk along until you see room 712 on your right? The door I need is the one opposite it, on your left. Thanks!
    plan: oor cf cf cf iol
    goal: R-709
    kinds: [polite, across, named-anchor, names]
  - id: gh-16
    start: R-706
    instruction: Exit 706 and turn right, take the first left into the lift lobby and go all the way to the end; housekeeping is the last door, on your right.
    plan: oor cf lt cf cf ior
    goal: R-752
    kinds: [turns, side-corridors, last, dead-end, names]
  - id: gh-17
    start: R-727
    instruction: Come out of 727 and go left, sorry, I mean right, and the Garden Suite is the second door on your left.
    plan: oor cf cf iol
    goal: R-750
    kinds: [correction, names, ordinals]
  - id: gh-18
    start: R-719
    instruction: okay so out the door turn left and uh walk past two doors on your left no wait three doors and go in the next one
    plan: ool cf cf cf cf iol
    goal: R-727
    kinds: [spoken, correction, cardinals, next]
  - id: gh-19
    start: R-702
    instruction: Leave room 702 and turn right. Walk the whole length of this corridor, past the plant and past the little hallway to the lifts, which you don't need. At the end, turn right and follow that corridor down past the window and the fire extinguisher to the next corner, then turn right again. From that corner count the doors on your left; room 727 is the fifth one.
    plan: oor cf cf cf cf cf cf cf rt cf cf cf cf cf rt cf cf cf cf cf iol
    goal: R-727
    kinds: [careful, long, turns, after-turn, ordinals, high-ordinals, names, side-corridors, negation]
  - id: gh-20
    start: R-734
    instruction: out R, thru lounge, 5th L
    plan: oor cf cf cf cf chr cf cf cf cf cf iol
    goal: R-709
    kinds: [terse, halls, after-turn, ordinals, high-ordinals]
  - id: gh-21
    start: R-724
    instruction: come out of 724 and go right. the door by the vending machine on your right is 728, don't go in that one, take the next one after it
    plan: oor cf cf cf cf ior
    goal: R-730
    kinds: [lowercase, negation, landmarks, next, named-anchor]
  - id: gh-22
    start: R-702
    instruction: leave 702, turn rigth, and tkae the frist door on the left after the plant
    plan: oor cf cf iol
    goal: R-705
    kinds: [typos, lowercase, landmarks, ordinals]
  - id: gh-23
    start: R-714
    instruction: Exit 714 to left, walking until the small corridor of the lifts and turn right inside it. Laundry is door next to ice machine, on left.
    plan: ool cf cf cf rt cf iol
    goal: R-751
    kinds: [non-native, turns, side-corridors, landmarks, names]
  - id: gh-24
    start: R-720
    instruction: Exit room 720, turn right and enter the last door on the right before the corner.
    plan: oor cf ior
    goal: R-722
    kinds: [simple, last]
  - id: gh-25
    start: R-733
    instruction: Leave 733 to the left, it's the very next door on your left.
    plan: ool cf iol
    goal: R-735
    kinds: [simple, next]
  - id: gh-26
    start: R-722
    instruction: Would you mind taking this up to 737? Leave 722 and turn right, go round the corner to the right and walk the full length of the next corridor, past the Garden Suite and the vending machine. Turn right at the end; 737 is the fourth door on the left. Thanks a lot!
    plan: oor cf rt cf cf cf cf cf cf cf rt cf cf cf cf iol
    goal: R-737
    kinds: [polite, long, turns, after-turn, ordinals, high-ordinals, names]
  - id: gh-27
    start: R-709
    instruction: so uh come out of seven oh nine and turn right and then like take the first right that little hallway to the lifts and go all the way to the end and housekeeping is on your right
    plan: oor cf cf rt cf cf ior
    goal: R-752
    kinds: [spoken, turns, side-corridors, dead-end, last, names]
  - id: gh-28
    start: R-731
    instruction: out L, skip 2 doors on R, take next
    plan: ool cf cf cf ior
    goal: R-740
    kinds: [terse, cardinals, next]
  - id: gh-29
    start: R-732
    instruction: From room 732, turn right and head to the corner, then turn right. Walk all the way up that side, past the restrooms, and go through the lounge at the end, where you'll bear right. Keep going until you see the hallway to the lifts on your left and turn into it. The laundry is the first door on your left, by the ice machine.
    plan: oor cf rt cf cf cf cf cf chr cf cf cf lt cf iol
    goal: R-751
    kinds: [careful, long, turns, halls, side-corridors, landmarks, names, ordinals]
