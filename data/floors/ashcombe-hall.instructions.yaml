map: ashcombe-hall.map.yaml
instructions:
  - id: uni-01
    start: R-91
    instruction: Leave reception, turn left, and go into the third door on the right.
    plan: ool cf cf cf ior
    goal: O-104
    kinds: [ordinals, simple]
  - id: uni-02
    start: R-92
    instruction: From the porters' lodge go right, at the end of the corridor turn left, and seminar room 2 is the second door on the right.
    plan: oor cf cf cf cf cf lt cf cf ior
    goal: R-98
    kinds: [turns, names, ordinals, side-corridors]
  - id: uni-03
    start: O-102
    instruction: where's the chemistry lab?
    plan: oor cf cf cf cf rt cf cf cf iol
    goal: R-95
    kinds: [goal-only, names, turns, side-corridors, lowercase]
  - id: uni-04
    start: O-101
    instruction: Exit office 101, go left, left at the T, right at the next T, and the server room is the second door on your left.
    plan: ool cf cf cf cf lt cf cf cf rt cf cf iol
    goal: R-102
    kinds: [turns, side-corridors, names, ordinals]
  - id: uni-05
    start: K-91
    instruction: R, R at T, 1st L
    plan: oor cf rt cf iol
    goal: O-108
    kinds: [terse, turns, ordinals, side-corridors]
  - id: uni-06
    start: O-107
    instruction: Leave Prof Marsh's office, turn left, walk straight past the corridor on your left and take the second door on your right.
    plan: ool cf cf cf ior
    goal: O-110
    kinds: [side-corridors, ordinals, names]
  - id: uni-07
    start: O-111
    instruction: exit 111 turn left and go in the 5th door on your left
    plan: ool cf cf cf cf cf cf iol
    goal: O-118
    kinds: [high-ordinals, ordinals, lowercase, side-corridors, names]
  - id: uni-08
    start: O-119
    instruction: Out of 119 turn left and take the first door on the left after the notice board.
    plan: ool cf cf cf cf iol
    goal: O-114
    kinds: [landmarks, side-corridors, ordinals, names]
  - id: uni-09
    start: R-99
    instruction: Come out of the library, turn right, and go into the first door on the left after the computer lab.
    plan: oor cf cf cf cf iol
    goal: O-116
    kinds: [named-anchor, side-corridors, names, ordinals]
  - id: uni-10
    start: R-97
    instruction: Leave seminar room 1, turn left, at the end go left - actually no, go right - and it's the last door on the left.
    plan: ool cf rt cf cf cf iol
    goal: O-118
    kinds: [correction, turns, last, names]
  - id: uni-11
    start: B-91
    instruction: from the toilets go straight across into lecture theatre A
    plan: oio
    goal: R-93
    kinds: [across, names, simple]
  - id: uni-12
    start: O-106
    instruction: hi, so I'm in office 106, the one at the very bottom end of the corridor, and I need you to go out and turn left, go up the corridor past the toilets and past where the entrance corridor comes in on the left, keep going past the lift, and at the very top where it ends you turn left, and then Dr Novak's office is the, like, second door on the left I think, yes second on the left
    plan: ool cf cf cf cf cf cf lt cf cf iol
    goal: O-113
    kinds: [spoken, long, side-corridors, turns, names, ordinals, landmarks]
  - id: uni-13
    start: O-118
    instruction: Could you please go to the porters' lodge for me?
    plan: oor cf cf cf lt cf cf cf rt cf cf cf cf cf iol
    goal: R-92
    kinds: [goal-only, polite, names, turns, side-corridors]
  - id: uni-14
    start: O-109
    instruction: Leave office 109, turn right, and go into the physics lab on your left - not the chemistry lab.
    plan: oor cf cf cf iol
    goal: R-96
    kinds: [negation, names, side-corridors]
  - id: uni-15
    start: O-104
    instruction: exit dr osei's offcie, trun rihgt, at the T go lfet, then the frist door on the rigth
    plan: oor cf cf lt cf ior
    goal: O-110
    kinds: [typos, turns, names, ordinals]
  - id: uni-16
    start: O-113
    instruction: Come out of Dr Novak's office, turn left and take the next door on the left.
    plan: ool cf iol
    goal: R-99
    kinds: [next, names, simple]
  - id: uni-17
    start: O-110
    instruction: leave 110 and turn left, walk past two doors on your left and go into the one at the dead end
    plan: ool cf cf cf cf iol
    goal: R-95
    kinds: [cardinals, dead-end, side-corridors, lowercase, names]
  - id: uni-18
    start: K-92
    instruction: From the staff kitchen go left, take the first corridor on your left, at the next junction turn right, and reception is at the very end on the right.
    plan: ool cf cf lt cf cf cf rt cf cf cf cf cf ior
    goal: R-91
    kinds: [turns, side-corridors, last, names, dead-end]
  - id: uni-19
    start: O-114
    instruction: Exit 114, turn left, and the library is at the end on your left.
    plan: ool cf cf iol
    goal: R-99
    kinds: [simple, names, dead-end]
  - id: uni-20
    start: B-92
    instruction: Out of the toilets turn left and into the room on the right just by the lift.
    plan: ool cf cf cf ior
    goal: R-98
    kinds: [landmarks, side-corridors]
  - id: uni-21
    start: R-93
    instruction: computer lab
    plan: ool cf cf cf lt cf cf cf lt cf ior
    goal: R-100
    kinds: [goal-only, terse, names, lowercase, turns, side-corridors]
  - id: uni-22
    start: O-117
    instruction: Please go out from office 117 to the left hand, in the corridor at left you turn left, you walk long, at the end you turn right, the cafe is first door in left hand.
    plan: ool cf lt cf cf cf rt cf iol
    goal: K-91
    kinds: [non-native, turns, side-corridors, names, ordinals]
  - id: uni-23
    start: R-98
    instruction: Would you mind going out of seminar room 2 to the left, and taking the third door on the right, please?
    plan: ool cf cf cf cf ior
    goal: O-107
    kinds: [polite, ordinals, side-corridors, names]
  - id: uni-24
    start: R-95
    instruction: seminar room 1 please
    plan: oor cf cf cf cf cf iol
    goal: R-97
    kinds: [goal-only, polite, names, side-corridors, lowercase]
