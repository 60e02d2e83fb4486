# Instructions on civic-centre.map.yaml, each with its gold plan written by hand (data/floors/README.md).
# Register tags (careful, spoken, non-native, terse, polite, lowercase, typos) sit beside the
# content kinds. Goal-only requests carry the gold plan that is shortest from the start; they are
# tagged goal-only and names only, not with the turns or halls their plan happens to take.
map: civic-centre.map.yaml
instructions:
  - id: civic-01
    start: O-805
    instruction: Exit office 805 and turn right. The toilets are the first door on your left.
    plan: oor cf iol
    goal: B-81
    kinds: [simple, names, ordinals]
  - id: civic-02
    start: O-801
    instruction: okay so come out of eight oh one and go left um just keep going straight through the crossroads and the registry is uh the first door on your left after that
    plan: ool cf cf cf cf iol
    goal: R-81
    kinds: [names, ordinals, turns, side-corridors, spoken, lowercase]
  - id: civic-03
    start: O-804
    instruction: out R, straight over crossing, 3rd R
    plan: oor cf cf cf cf ior
    goal: O-808
    kinds: [ordinals, turns, side-corridors, terse]
  - id: civic-04
    start: O-809
    instruction: Go out from office 809, make left and walk until waiting area. Go straight through it and enter in the second on the right door.
    plan: ool cf cf chs cf ior
    goal: R-87
    kinds: [names, halls, ordinals, after-turn, non-native]
  - id: civic-05
    start: O-807
    instruction: Could you please take me to the passport desk? Thank you!
    plan: ool cf cf cf chl ior
    goal: R-83
    kinds: [goal-only, names, polite]
  - id: civic-06
    start: K-81
    instruction: When you come out of the cafe, turn right and walk along the corridor towards the waiting area. You will pass the noticeboard on the way; don't worry about it, just keep going. When you reach the ticket machine, right before the waiting area opens up, the door on your right next to the machine is office 812. That is where you need to go.
    plan: oor cf cf cf cf ior
    goal: O-812
    kinds: [landmarks, names, careful]
  - id: civic-07
    start: O-802
    instruction: Exit 802 and turn left, sorry, I mean rigth. Go staright down past the crossing, its the sixth door on you're right.
    plan: oor cf cf cf cf cf cf cf ior
    goal: O-810
    kinds: [correction, high-ordinals, ordinals, turns, side-corridors, names, typos]
  - id: civic-08
    start: O-823
    instruction: leave office 823 to the left and go up the corridor, pass 3 doors on your left and the committee room is the next one after those
    plan: ool cf cf cf cf cf iol
    goal: R-86
    kinds: [cardinals, next, names, side-corridors, lowercase]
  - id: civic-09
    start: B-81
    instruction: Come out of the toilets and turn right, then go straight over the crossroads. The registry is on your left; you want the second door after it, on the same side.
    plan: oor cf cf cf cf cf iol
    goal: O-809
    kinds: [named-anchor, names, ordinals, turns, side-corridors]
  - id: civic-10
    start: O-805
    instruction: Go out of office 805 and turn left, then turn left at the crossing. Room 92, the training room, is the third door on your left.
    plan: ool cf lt cf cf cf iol
    goal: R-92
    kinds: [turns, after-turn, ordinals, names, side-corridors]
  - id: civic-11
    start: O-811
    instruction: so you come out of eight eleven and go right and then at the crossroads you wanna hang a right and it's like the fourth door on your right
    plan: oor cf cf cf cf cf rt cf cf cf cf cf ior
    goal: K-83
    kinds: [turns, after-turn, high-ordinals, ordinals, side-corridors, names, spoken, lowercase]
  - id: civic-12
    start: O-813
    instruction: records room pls
    plan: ool cf cf cf cf iol
    goal: R-82
    kinds: [goal-only, names, terse, lowercase]
  - id: civic-13
    start: R-81
    instruction: From the registry, go straight across the corridor into the cafe.
    plan: oio
    goal: K-81
    kinds: [across, names, simple]
  - id: civic-14
    start: O-816
    instruction: Out of 816, go left and cross waiting area straight. Don't take first door on your left, take the one after.
    plan: ool cf cf chs cf iol
    goal: O-810
    kinds: [negation, halls, after-turn, ordinals, next, names, non-native]
  - id: civic-15
    start: O-825
    instruction: exit office 825 and turn right, go to the end, last door on the right
    plan: oor cf ior
    goal: O-823
    kinds: [simple, last, dead-end, names, lowercase]
  - id: civic-16
    start: R-95
    instruction: Leave the IT helpdesk and turn right, then walk all the way down the corridor until you reach the crossroads; the lifts are just beyond it, you don't need them. Turn left at the crossroads and follow that corridor to the waiting area. Go straight through the waiting area and carry on to the very end of the corridor on the other side. The records room is the last door on your left.
    plan: oor cf cf cf cf cf lt cf cf cf cf cf chs cf cf cf cf iol
    goal: R-82
    kinds: [long, turns, halls, last, dead-end, names, side-corridors, careful]
  - id: civic-17
    start: O-816
    instruction: Where is interview room? I need go there.
    plan: ool cf cf chr cf cf ior
    goal: R-84
    kinds: [goal-only, names, non-native]
  - id: civic-18
    start: O-824
    instruction: Come out of office 824, turn right and head up past the lifts and across the crossroads. The council chamber is two doors past the lifts on your right.
    plan: oor cf cf cf cf cf ior
    goal: R-85
    kinds: [landmarks, cardinals, names, turns, side-corridors]
  - id: civic-19
    start: O-808
    instruction: Hi! Could you bring this to office 820? Go out and turn left... actually no, turn right, and at the waiting area take the way out on your left. It's the second door on the right after that. Thanks so much!
    plan: oor cf cf chl cf ior
    goal: O-820
    kinds: [correction, halls, after-turn, ordinals, names, polite]
  - id: civic-20
    start: K-81
    instruction: frm the cafe trun left, go strait over the crossing, office 803 is on you're rigth, oposite the toilets
    plan: ool cf cf cf ior
    goal: O-803
    kinds: [names, named-anchor, across, turns, side-corridors, typos, lowercase]
  - id: civic-21
    start: R-86
    instruction: um just go out of the committee room turn right and it's the next door uh on the right
    plan: oor cf ior
    goal: O-827
    kinds: [simple, next, names, spoken, lowercase]
  - id: civic-22
    start: O-822
    instruction: Starting from office 822, up at the far end of the passport corridor, turn left as you come out and walk back down towards the waiting area. When you get there, bear right across the waiting area into the long corridor heading west. Keep walking along it, straight over the crossroads where the other corridor crosses, past the plants, all the way to the end. Office 801 is the very last door on your right.
    plan: ool cf cf cf chr cf cf cf cf cf cf cf cf ior
    goal: O-801
    kinds: [long, halls, last, dead-end, names, turns, side-corridors, careful]
  - id: civic-23
    start: O-828
    instruction: out L, L at crossroads, straight thru waiting area, 3rd L
    plan: ool cf lt cf cf cf cf cf chs cf cf iol
    goal: R-88
    kinds: [long, turns, halls, after-turn, ordinals, side-corridors, terse]
  - id: civic-24
    start: O-806
    instruction: come out of 806 and go rigth, the noticeboard is a bit further on, take the dorr right after it on your right
    plan: oor cf cf ior
    goal: O-810
    kinds: [landmarks, next, names, typos, lowercase]
  - id: civic-25
    start: R-94
    instruction: Would you mind heading out of the members' room to your left and taking the fourth door on your left, please? It's the baby changing room, just after the lifts.
    plan: ool cf cf cf cf cf cf iol
    goal: B-82
    kinds: [high-ordinals, ordinals, landmarks, names, turns, side-corridors, polite]
  - id: civic-26
    start: O-814
    instruction: Exit office 814 and go to right. Skip first two rooms on right side, enter in third.
    plan: oor cf cf cf ior
    goal: K-82
    kinds: [cardinals, ordinals, names, non-native]
  - id: civic-27
    start: R-94
    instruction: hey um i need to get to the registry
    plan: ool cf cf cf cf lt cf iol
    goal: R-81
    kinds: [goal-only, names, spoken, lowercase]
  - id: civic-28
    start: O-821
    instruction: From office 821 go in the room in front of you, the interview room.
    plan: oio
    goal: R-84
    kinds: [across, names, simple, non-native]
  - id: civic-29
    start: R-87
    instruction: Exit the post room to the right and go to the end of the corridor. The records room, no sorry, the office opposite the records room, office 818.
    plan: oor cf cf cf ior
    goal: O-818
    kinds: [correction, names, named-anchor, across, dead-end]
  - id: civic-30
    start: O-826
    instruction: Head out of office 826 to the right. At the crossroads don't turn, keep straight on, and go into the second door on the left after the crossroads.
    plan: oor cf cf cf iol
    goal: R-86
    kinds: [negation, turns, side-corridors, ordinals, names]
  - id: civic-31
    start: O-801
    instruction: Out of 801, go left; it's four doors down on your left, past the crossroads.
    plan: ool cf cf cf cf cf iol
    goal: O-807
    kinds: [cardinals, names, turns, side-corridors]
  - id: civic-32
    start: O-824
    instruction: okay leave office eight twenty four go right and walk up the whole way past the crossroads and the vending machine and it's the seventh door on the left the i t helpdesk right at the end
    plan: oor cf cf cf cf cf cf cf cf iol
    goal: R-95
    kinds: [high-ordinals, ordinals, last, dead-end, names, turns, side-corridors, spoken, lowercase]
