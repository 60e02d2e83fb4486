map: riverside-leisure.map.yaml
instructions:
  - id: gym-01
    start: R-80
    instruction: Exit reception, turn left, cross the foyer and go straight on into the pool corridor. The men's changing room is the first door on the left.
    plan: ool cf chs cf iol
    goal: B-71
    kinds: [halls, names, ordinals]
  - id: gym-02
    start: O-89
    instruction: leave the cleaners' room, go right, through the foyer and left; the gym is the first on your left
    plan: oor cf cf cf cf chl cf iol
    goal: R-83
    kinds: [halls, lowercase, names, ordinals]
  - id: gym-03
    start: R-79
    instruction: where's the café?
    plan: ool cf cf cf cf chl cf iol
    goal: K-71
    kinds: [goal-only, names, halls, lowercase]
  - id: gym-04
    start: B-72
    instruction: Out of the women's changing room go left, at the foyer turn left, and squash court 2 is the third door on the right.
    plan: ool cf chl cf cf cf ior
    goal: R-78
    kinds: [halls, ordinals, names]
  - id: gym-05
    start: O-84
    instruction: L, foyer L, 2nd R
    plan: ool cf cf chl cf cf ior
    goal: O-87
    kinds: [terse, halls, ordinals]
  - id: gym-06
    start: K-71
    instruction: okay so when you come out of the café you're gonna go right, up to the big foyer bit, and then you go right, towards where the squash courts are, and just keep going, past the sports hall and the coaches' office and then past the squash courts too, right to the very end, and the climbing wall's the last door, it's on your right, you can't miss it
    plan: oor cf chr cf cf cf cf ior
    goal: R-79
    kinds: [spoken, long, halls, last, names, dead-end, lowercase]
  - id: gym-07
    start: R-81
    instruction: Come out of the crèche, turn right, cross the foyer into the west corridor and enter the door on the right by the water cooler.
    plan: oor cf cf cf chl cf ior
    goal: R-84
    kinds: [landmarks, halls, names]
  - id: gym-08
    start: R-77
    instruction: go across from squash court 1 to squash court 2
    plan: oio
    goal: R-78
    kinds: [across, names, simple, lowercase]
  - id: gym-09
    start: O-91
    instruction: physio -> turn left, it's the door at the dead end on the left
    plan: ool cf iol
    goal: R-85
    kinds: [dead-end, terse, lowercase, last]
  - id: gym-10
    start: O-83
    instruction: Leave the coaches' office, turn right, and go through the foyer - don't turn, go straight - then take the second door on the left.
    plan: oor cf cf chs cf cf iol
    goal: O-91
    kinds: [negation, halls, ordinals, names]
  - id: gym-11
    start: O-82
    instruction: Please, could you bring me to lost property? I think it is near the entrance.
    plan: ool cf cf cf cf chs cf cf cf cf ior
    goal: R-82
    kinds: [goal-only, polite, names, halls, non-native]
  - id: gym-12
    start: R-74
    instruction: From the spectator gallery turn right, walk past two doors on your right and go into the third.
    plan: oor cf cf cf ior
    goal: B-71
    kinds: [cardinals, names]
  - id: gym-13
    start: R-84
    instruction: exit the dance studio to the left, cross the foyer to the right, fourth door on the left
    plan: ool cf chr cf cf cf cf iol
    goal: O-89
    kinds: [high-ordinals, ordinals, halls, lowercase, names]
  - id: gym-14
    start: O-87
    instruction: Turn left out of membership, cross the foyer to the right and take the first door on the left after the sports hall.
    plan: ool cf cf chr cf cf iol
    goal: O-83
    kinds: [named-anchor, halls, names, ordinals]
  - id: gym-15
    start: R-85
    instruction: Out of spin studio turn left, sorry I mean right, then at the foyer go left and the pool's the second door on your left.
    plan: oor cf cf cf chl cf cf iol
    goal: R-71
    kinds: [correction, halls, names, ordinals]
  - id: gym-16
    start: R-76
    instruction: exti the equipmnet store, go lfet, cross the foyer strait on and its the thrid door on the rigth
    plan: ool cf chs cf cf cf ior
    goal: K-72
    kinds: [typos, halls, ordinals, lowercase, names]
  - id: gym-17
    start: O-81
    instruction: Leave the lifeguards' room, turn left and go into the spectator gallery on your left.
    plan: ool cf iol
    goal: R-74
    kinds: [simple, names]
  - id: gym-18
    start: B-73
    instruction: Leave the toilets, turn left, and take the last door on the right.
    plan: ool cf cf ior
    goal: R-82
    kinds: [last, dead-end, names]
  - id: gym-19
    start: O-92
    instruction: come out of the trainers' office, go right and into the next door on your right
    plan: oor cf ior
    goal: K-72
    kinds: [next, lowercase, names]
  - id: gym-20
    start: R-75
    instruction: Good morning! Would you be so kind as to fetch a first aid kit for me? When you come out of the sports hall, turn right and head back to the foyer, then turn right again so you are walking towards the swimming pool, go past both changing rooms and the pool itself, and first aid is the door on the right just after the pool. Thank you ever so much!
    plan: oor cf chr cf cf cf ior
    goal: R-73
    kinds: [long, polite, halls, names, named-anchor]
  - id: gym-21
    start: R-73
    instruction: sauna
    plan: ool cf iol
    goal: R-72
    kinds: [goal-only, terse, names, lowercase]
  - id: gym-22
    start: R-82
    instruction: You exit from the lost property and go on left hand, you pass the foyer direct, and you enter in the last door on the right hand.
    plan: ool cf cf cf cf chs cf cf cf cf ior
    goal: O-82
    kinds: [non-native, halls, last, names]
  - id: gym-23
    start: O-85
    instruction: Exit the referees' room, turn right, cross the foyer, go left towards the entrance, and it's the first door on your right.
    plan: oor cf cf cf cf chl cf ior
    goal: R-80
    kinds: [halls, ordinals, names]
  - id: gym-24
    start: O-88
    instruction: From the manager's office go right; the door on the left by the statue.
    plan: oor cf iol
    goal: O-89
    kinds: [landmarks, simple, names]
