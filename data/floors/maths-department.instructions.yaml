# Instructions on maths-department.map.yaml, each with its gold plan written by hand (data/floors/README.md).
# Register tags (careful, spoken, non-native, terse, polite, lowercase, typos) say how it is written;
# the others say what it contains. goal-only items carry the shortest plan to the room they name.
map: maths-department.map.yaml
instructions:
  - id: md-01
    start: O-603
    instruction: Come out of office 603 and turn left. Walk up the corridor past the notice board; at the water cooler a corridor goes off to your right, take it. It is short and brings you into the foyer. Go straight across the foyer, and the Noether room is the first door on your left as you come out the other side.
    plan: ool cf cf rt cf cf chs iol
    goal: R-62
    kinds: [careful, long, turns, side-corridors, halls, after-turn, ordinals, names]
  - id: md-02
    start: O-602
    instruction: okay so uh you go out of six oh two and turn right and just go straight up it's the sixth door on the left six thirteen
    plan: oor cf cf cf cf cf cf iol
    goal: O-613
    kinds: [spoken, ordinals, high-ordinals, names]
  - id: md-03
    start: O-622
    instruction: "622: out R, R at crossing, 2nd R"
    plan: oor cf rt cf cf ior
    goal: R-62
    kinds: [terse, turns, after-turn, ordinals]
  - id: md-04
    start: O-623
    instruction: Could you take me to the library, please?
    plan: ool cf lt cf cf cf iol
    goal: R-64
    kinds: [polite, goal-only, names]
  - id: md-05
    start: O-609
    instruction: um where's the turing room
    plan: oor cf cf iol
    goal: R-61
    kinds: [spoken, goal-only, names]
  - id: md-06
    start: O-604
    instruction: computer lab?
    plan: oor cf cf rt cf cf chr cf iol
    goal: R-60
    kinds: [terse, goal-only, names]
  - id: md-07
    start: O-617
    instruction: Go out from office and turn to right, walk passing three doors on right side, next door is office 625, enter in.
    plan: oor cf cf cf cf cf ior
    goal: O-625
    kinds: [non-native, cardinals, next, names]
  - id: md-08
    start: O-604
    instruction: exit 604 turn rihgt and go up past the printer, the toilets are the frist door on your right after it
    plan: oor cf cf cf cf cf ior
    goal: B-61
    kinds: [typos, lowercase, landmarks, ordinals, names]
  - id: md-09
    start: R-62
    instruction: Leave the Noether room and turn right, then bear left across the foyer into the short corridor. The department office is the first door on your left.
    plan: oor chl iol
    goal: O-616
    kinds: [halls, after-turn, ordinals, names]
  - id: md-10
    start: R-61
    instruction: Cross the corridor from the Turing room to office 605.
    plan: oio
    goal: O-605
    kinds: [across, simple, names]
  - id: md-11
    start: O-607
    instruction: Exit office 607 to the left and make an immediate right into the short corridor. The common room is the first door on your left; I need the office across from it, 610.
    plan: ool rt cf ior
    goal: O-610
    kinds: [across, named-anchor, names, turns, side-corridors]
  - id: md-12
    start: O-626
    instruction: so you leave six twenty six and go right and it's the third door on your left uh no sorry the fourth one the fourth door on the left
    plan: oor cf cf cf cf cf iol
    goal: O-621
    kinds: [spoken, correction, ordinals, high-ordinals]
  - id: md-13
    start: O-624
    instruction: leave office 624 turning right. when you get to the crossroads don't turn, go straight on, and 618 is the second door on your right after it
    plan: oor cf cf cf cf cf ior
    goal: O-618
    kinds: [lowercase, negation, turns, side-corridors, ordinals, names]
  - id: md-14
    start: O-602
    instruction: Please exit 602 and turn right. The Turing room will be on your right; don't go in there, I need the next door on the right after it. Thank you!
    plan: oor cf cf cf cf ior
    goal: O-606
    kinds: [polite, negation, named-anchor, next, names, side-corridors]
  - id: md-15
    start: O-611
    instruction: Leave office 611, turn left, and enter the last door on the left at the end of the hall.
    plan: ool cf cf iol
    goal: O-615
    kinds: [simple, last, dead-end]
  - id: md-16
    start: O-605
    instruction: Leave office 605 and turn left. At the water cooler turn right and walk down the short corridor into the foyer. Go straight across the foyer and keep going; you will come to a crossroads with the other long corridor. Go straight over it, and the library is at the very end of that corridor, the last door on the left.
    plan: ool cf rt cf cf chs cf cf sp cf cf cf iol
    goal: R-64
    kinds: [careful, long, turns, side-corridors, halls, last, dead-end, names]
  - id: md-17
    start: O-618
    instruction: Come out of office 618 and turn left, then carry on over the crossroads. Office 622 is the first door on your left once you are past it. Do not stop there; carry on, and the office you want is the second door after 622 on that same side of the corridor.
    plan: ool cf cf cf cf cf iol
    goal: O-624
    kinds: [careful, named-anchor, ordinals, names, turns, side-corridors]
  - id: md-18
    start: O-619
    instruction: Exit the office and go to right, walk across crossroad. Store room is door by the fire extinguisher, on left hand.
    plan: oor cf cf cf cf iol
    goal: R-66
    kinds: [non-native, landmarks, names, turns, side-corridors]
  - id: md-19
    start: O-601
    instruction: turn left out of 601 and its four doors down on the right
    plan: ool cf cf cf cf cf ior
    goal: O-608
    kinds: [lowercase, cardinals, side-corridors]
  - id: md-20
    start: O-613
    instruction: 613 -> out R, pass 2 doors L, 3rd L
    plan: oor cf cf cf cf iol
    goal: R-61
    kinds: [terse, cardinals, ordinals, side-corridors]
  - id: md-21
    start: O-614
    instruction: Could you go out of 614 to the right, turn left at the crossroads, and take the fourth door on your left, please?
    plan: oor cf cf lt cf cf cf cf iol
    goal: O-626
    kinds: [polite, turns, after-turn, ordinals, high-ordinals, dead-end]
  - id: md-22
    start: O-601
    instruction: exit 601 turn left, then its the firts door on the letf after the notice baord
    plan: ool cf cf cf iol
    goal: O-607
    kinds: [typos, lowercase, landmarks, ordinals]
  - id: md-23
    start: O-616
    instruction: Excuse me, could you show me to the kitchen?
    plan: oor chl ior
    goal: K-61
    kinds: [polite, goal-only, names, halls]
  - id: md-24
    start: O-606
    instruction: Exit office 606 and turn left; the Turing room is the first door on your left.
    plan: ool cf cf iol
    goal: R-61
    kinds: [simple, ordinals, names, side-corridors]
  - id: md-25
    start: R-63
    instruction: Leave common room, turn to left. Office 612 is next door on your right.
    plan: ool cf ior
    goal: O-612
    kinds: [non-native, simple, next, names]
  - id: md-26
    start: O-627
    instruction: okay so from six twenty seven you go left and then right at the crossroads and like straight through the foyer and then at the end of that bit you go left and it's all the way at the end the last one on the right six oh one
    plan: ool cf cf cf rt cf cf chs cf cf lt cf cf cf ior
    goal: O-601
    kinds: [spoken, long, turns, halls, last, dead-end, names, side-corridors]
  - id: md-27
    start: O-612
    instruction: exit 612 to the left, at the end trun rigth, and it's the thrid door on yuor left
    plan: ool cf cf rt cf cf iol
    goal: O-611
    kinds: [typos, lowercase, turns, after-turn, ordinals, side-corridors]
  - id: md-28
    start: O-614
    instruction: Out of 614 go right. At the crossroads go left - no, sorry, right - and then it's the second door on your left.
    plan: oor cf cf rt cf cf iol
    goal: O-619
    kinds: [correction, turns, after-turn, ordinals]
  - id: md-29
    start: R-67
    instruction: Go out from lecture theatre to left, in foyer turn right, go until crossing and make left, the first office on right side is 623.
    plan: ool chr cf cf lt cf ior
    goal: O-623
    kinds: [non-native, long, halls, turns, after-turn, ordinals, names]
