# Instructions on south-labs.map.yaml, each with its gold plan written by hand (data/floors/README.md).
map: south-labs.map.yaml
instructions:
  - id: sl-01
    start: lab-3a
    instruction: Exit lab 3a and turn left. At the T turn right; enter the second door on the right.
    plan: ool cf cf cf cf rt cf cf ior
    goal: WC-2
    kinds: [turns, ordinals, names]
  - id: sl-02
    start: O-518
    instruction: Leave office 518 and turn left. Turn left at the next hallway, go all the way down into the lobby and take the hallway on the right. The last door on the left.
    plan: ool cf lt cf cf cf cf cf chr cf cf cf iol
    goal: R-51
    kinds: [turns, halls, last, long]
  - id: sl-03
    start: O-536
    instruction: Exit office 536 to the left, cross the lobby, and go straight into the corridor ahead. Office 544 is the second door on your right.
    plan: ool cf cf cf chs cf cf ior
    goal: O-544
    kinds: [halls, names, ordinals]
  - id: sl-04
    start: K-51
    instruction: Exit the kitchen and turn left. In the lobby bear right into the long hallway and go up to the T. Turn left and enter the third door on the left.
    plan: ool cf cf cf chr cf cf cf cf cf lt cf cf cf iol
    goal: O-510
    kinds: [halls, turns, ordinals, long]
  - id: sl-05
    start: O-502
    instruction: Exit office 502 and turn left. Go into the lobby and take the hallway on the left; the reception is the first door on your left, by the sofa.
    plan: ool cf chl cf iol
    goal: O-541
    kinds: [halls, names, landmarks, ordinals]
  - id: sl-06
    start: O-507
    instruction: Exit office 507 to the right and enter lab 3b, the second door on your right.
    plan: oor cf cf ior
    goal: lab-3b
    kinds: [names, ordinals]
  - id: sl-07
    start: WC-1
    instruction: Leave the bathroom and walk straight across into office 507.
    plan: oio
    goal: O-507
    kinds: [across, names, simple]
  - id: sl-08
    start: O-510
    instruction: Exit office 510 and turn right. Walk past the kitchen and the hallway on your right, then take the door on the left just after that.
    plan: oor cf cf cf cf iol
    goal: O-519
    kinds: [side-corridors, landmarks]
  - id: sl-09
    start: O-519
    instruction: Go out of office 519 and turn right. Take the first left and walk down to the lobby. Cross it and take the corridor on the left, then enter the third door on your left.
    plan: oor cf lt cf cf cf cf cf chl cf cf cf iol
    goal: O-545
    kinds: [turns, halls, ordinals, long]
  - id: sl-10
    start: R-50
    instruction: Leave room 50 and turn right. Pass four doors on your left and enter the fifth.
    plan: oor cf cf cf cf cf cf iol
    goal: O-510
    kinds: [cardinals, ordinals, side-corridors]
  - id: sl-11
    start: O-513
    instruction: exit office 513 and turn left. turn right at the first hallway, lab 3c is the second door on your right
    plan: ool cf cf rt cf cf ior
    goal: lab-3c
    kinds: [turns, ordinals, names]
  - id: sl-12
    start: O-545
    instruction: Exit office 545 turning right; cross the lobby straight on and go into the last office on the right.
    plan: oor cf cf cf chs cf cf cf ior
    goal: O-536
    kinds: [halls, last]
  - id: sl-13
    start: O-531
    instruction: Exit the office and turn right. In the lobby turn left and walk up the long corridor. Go into the bathroom, the last door on the right before the T.
    plan: oor cf chl cf cf cf cf ior
    goal: WC-1
    kinds: [halls, last, names]
  - id: sl-14
    start: WC-2
    instruction: Exit the bathroom and turn left. Turn left again at the hallway, and take the first door on your right.
    plan: ool cf cf lt cf ior
    goal: O-507
    kinds: [turns, ordinals]
  - id: sl-15
    start: O-517
    instruction: Exit office 517 and turn right. The kitchen is the first door on your left.
    plan: oor cf iol
    goal: K-50
    kinds: [simple, names, ordinals]
  - id: sl-16
    start: O-504
    instruction: leave 504 and turn right. at the end turn right, and enter office 517 on the left.
    plan: oor cf cf cf rt iol
    goal: O-517
    kinds: [turns, names]
  - id: sl-17
    start: lab-3c
    instruction: exit the lab, go rigth, in the lobby trun left, frist door on teh right
    plan: oor cf cf cf chl cf ior
    goal: O-542
    kinds: [typos, halls, ordinals]
  - id: sl-18
    start: O-534
    instruction: Exit the copy room and turn right, then enter the door at the end on your left.
    plan: oor cf iol
    goal: R-51
    kinds: [simple, names, last]
  - id: sl-19
    start: O-522
    instruction: Exit office 522, turn left. Walk past WC 2 and office 518, take a left at the hallway, walk down to the lobby and go right. Office 532 is the first door on the right.
    plan: ool cf cf cf lt cf cf cf cf cf chr cf ior
    goal: O-532
    kinds: [names, turns, halls, long]
