# Instructions on riverside-clinic.map.yaml, each with its gold plan written by hand (data/floors/README.md).
map: riverside-clinic.map.yaml
instructions:
  - id: rc-01
    start: R-102
    instruction: Hi, could you show me the way to radiology, please?
    plan: oor cf cf cf cf cf rt cf cf cf cf iol
    goal: R-120
    kinds: [polite, goal-only, names, turns, side-corridors]
  - id: rc-02
    start: O-713
    instruction: uh yeah i need to get to the pharmacy
    plan: ool cf cf cf cf cf chr cf ior
    goal: R-121
    kinds: [spoken, lowercase, goal-only, names, halls]
  - id: rc-03
    start: O-714
    instruction: reception?
    plan: ool cf rt cf cf cf cf cf ior
    goal: O-710
    kinds: [terse, goal-only, names, turns, side-corridors]
  - id: rc-04
    start: R-101
    instruction: Come out of consulting room 101 and turn left, so you're walking away from the dead end. Follow the long corridor all the way along; you'll pass the water cooler, then the radiology corridor going off on your right, then the pharmacy and reception just before the waiting area. Cross the waiting area and take the corridor on your left. Ultrasound is the second door on your left, by the wheelchairs.
    plan: ool cf cf cf cf cf cf cf cf cf cf cf chl cf cf iol
    goal: R-123
    kinds: [careful, long, halls, after-turn, ordinals, side-corridors, landmarks, names]
  - id: rc-05
    start: R-104
    instruction: Exit room 104 to the right and walk past the side corridor on your right. The pharmacy is the eighth door on your left.
    plan: oor cf cf cf cf cf cf cf cf cf iol
    goal: R-121
    kinds: [high-ordinals, ordinals, side-corridors, names]
  - id: rc-06
    start: O-705
    instruction: Go out of office 705 and make left, you walk long, pass the corridor of radiology, and room 105 is in sixth door at right side.
    plan: ool cf cf cf cf cf cf cf ior
    goal: R-105
    kinds: [non-native, high-ordinals, ordinals, side-corridors, names]
  - id: rc-07
    start: O-701
    instruction: out of office 701 turn left, pass three doors on your left and go into the fourth one
    plan: ool cf cf cf cf cf iol
    goal: R-104
    kinds: [lowercase, cardinals, ordinals, side-corridors]
  - id: rc-08
    start: R-124
    instruction: come out of blood tests, trun rihgt, at the main corridor go rigth again and take the thrid door on you're right
    plan: oor cf rt cf cf cf ior
    goal: O-704
    kinds: [typos, lowercase, turns, after-turn, ordinals, side-corridors]
  - id: rc-09
    start: R-103
    instruction: Would you mind popping out of room 103 to the left and taking the first door on the left after the water cooler? Thank you so much.
    plan: ool cf cf iol
    goal: R-107
    kinds: [polite, landmarks, ordinals]
  - id: rc-10
    start: O-703
    instruction: Exit office 703, turn right, and go into the door on your right by the plant, the treatment room.
    plan: oor cf ior
    goal: R-122
    kinds: [landmarks, names, simple]
  - id: rc-11
    start: O-714
    instruction: R out of 714, 2 doors past the lockers on R
    plan: oor cf cf cf ior
    goal: O-718
    kinds: [terse, landmarks, cardinals]
  - id: rc-12
    start: O-706
    instruction: Exit office 706, turn left, and go into the office across from ultrasound.
    plan: ool cf ior
    goal: O-708
    kinds: [named-anchor, across, names]
  - id: rc-13
    start: K-71
    instruction: Leave the staff room and turn right. Office 706 is the second door on your right after the toilets.
    plan: oor cf cf cf cf ior
    goal: O-706
    kinds: [named-anchor, ordinals, names]
  - id: rc-14
    start: R-109
    instruction: okay so out of one oh nine go left and um it's the one right before reception on your right
    plan: ool cf cf cf cf cf ior
    goal: O-705
    kinds: [spoken, lowercase, named-anchor, side-corridors, names]
  - id: rc-15
    start: R-107
    instruction: straight across to 106
    plan: oio
    goal: R-106
    kinds: [terse, lowercase, across, names, simple]
  - id: rc-16
    start: O-718
    instruction: Exit office 718, go to main corridor. There not turn left to consulting rooms, you turn right, and reception is last door on right before waiting area.
    plan: ool cf cf cf cf rt cf cf cf cf cf ior
    goal: O-710
    kinds: [non-native, negation, turns, side-corridors, last, names]
  - id: rc-17
    start: R-123
    instruction: out of ultrasound go right, down to the waiting area and turn right into the long corridor. it's not reception on the left but the next door on the left after it.
    plan: oor cf cf chr cf cf iol
    goal: O-705
    kinds: [lowercase, negation, halls, named-anchor, next, names]
  - id: rc-18
    start: O-707
    instruction: Exit office 707 and turn left, sorry, I mean right. Then it's the third door on your right.
    plan: oor cf cf cf ior
    goal: O-712
    kinds: [correction, ordinals]
  - id: rc-19
    start: O-716
    instruction: okay go out turn left and uh at the end of that hallway turn left no wait right and then it's the second door on the right
    plan: ool cf cf rt cf cf ior
    goal: O-702
    kinds: [spoken, lowercase, correction, turns, after-turn, ordinals, side-corridors]
  - id: rc-20
    start: O-708
    instruction: Exit office 708, turn right, and enter the first door on your right.
    plan: oor cf ior
    goal: O-709
    kinds: [simple, ordinals]
  - id: rc-21
    start: WC-71
    instruction: Leave the bathroom, turn left, and take the next door on your left.
    plan: ool cf iol
    goal: R-104
    kinds: [next, simple]
  - id: rc-22
    start: R-108
    instruction: L out, all the way to the end, last L
    plan: ool cf cf cf cf iol
    goal: R-102
    kinds: [terse, last, dead-end]
  - id: rc-23
    start: R-120
    instruction: Could you leave radiology, turn right and go up to the main corridor, then right again? Keep going all the way to the waiting area and take the corridor on the left. Skip the first three doors on your left; office 711 is the next one. Thanks!
    plan: oor cf cf cf cf rt cf cf cf cf cf cf chl cf cf cf cf iol
    goal: O-711
    kinds: [polite, long, turns, halls, after-turn, cardinals, next, side-corridors, names]
  - id: rc-24
    start: O-709
    instruction: Leave office 709 and turn left, back down towards the waiting area. Cross the waiting area and turn right into the long corridor; the pharmacy will be on your right straight away. Keep going past the plant, and past the radiology corridor that goes off on your left - don't go down there. Consulting room 107 is the second door on your right after that corridor.
    plan: ool cf cf cf chr cf cf cf cf cf cf cf cf ior
    goal: R-107
    kinds: [careful, long, halls, side-corridors, negation, ordinals, names]
  - id: rc-25
    start: R-106
    instruction: turn right out of 106, walk past four doors on your rigth and go in the fifth one
    plan: oor cf cf cf cf cf cf ior
    goal: O-705
    kinds: [typos, lowercase, cardinals, ordinals, high-ordinals, side-corridors]
  - id: rc-26
    start: O-701
    instruction: Exit 701 left, take the hallway on your left right away and go into the first door on the left, blood tests.
    plan: ool cf lt cf iol
    goal: R-124
    kinds: [turns, after-turn, side-corridors, ordinals, names]
  - id: rc-27
    start: O-717
    instruction: Can you bring these files to the staff room?
    plan: ool cf cf cf rt cf cf cf cf cf cf chl cf cf cf cf cf iol
    goal: K-71
    kinds: [polite, goal-only, names, long, turns, halls, side-corridors]
  - id: rc-28
    start: O-704
    instruction: R, thru waiting area, L, 2nd R
    plan: oor cf cf cf chl cf cf ior
    goal: O-708
    kinds: [terse, halls, after-turn, ordinals]
  - id: rc-29
    start: O-711
    instruction: turn left out of 711, staff room is at the very end on yuor left
    plan: ool cf iol
    goal: K-71
    kinds: [typos, lowercase, dead-end, last, names, simple]
  - id: rc-30
    start: O-702
    instruction: Come out of office 702 and turn left, away from the waiting area. Walk all the way down the long corridor to the dead end at the far end. You'll pass the radiology corridor on your left and then the water cooler; keep going past both. Consulting room 101 is the very last door on your right, at the end, opposite room 102.
    plan: ool cf cf cf cf cf cf cf ior
    goal: R-101
    kinds: [careful, long, dead-end, last, side-corridors, named-anchor, across, names]
