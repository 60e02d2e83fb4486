map: ashgrove-vet-hospital.map.yaml
instructions:
  - id: vet-01
    start: O-501
    instruction: From reception turn right, sorry, left, go through the waiting area and straight on. Dr Mensah is the first door on the right.
    plan: ool cf cf cf chs cf ior
    goal: O-506
    kinds: [correction, names, ordinals, halls]
  - id: vet-02
    start: R-401
    instruction: pharmacy?
    plan: oor cf cf cf chl cf iol
    goal: R-404
    kinds: [goal-only, names, lowercase, halls]
  - id: vet-03
    start: R-402
    instruction: Consulting room 3 is right across from consulting room 2.
    plan: oio
    goal: R-403
    kinds: [across, names, simple]
  - id: vet-04
    start: O-502
    instruction: go out of the nurses offcie to the rigth, strait accross the waiting area, pass 2 doors on the rihgt and the dentle suite is the nxt one
    plan: oor cf chs cf cf cf ior
    goal: R-407
    kinds: [typos, lowercase, names, cardinals, next, halls]
  - id: vet-05
    start: O-505
    instruction: Hi, I've just dropped my cat off and the nurse asked me to bring her blanket along to the cat ward, but I've forgotten the way she told me. I think you leave Dr Hughes's room to the left, take the first corridor on the right, follow it round the corner to the left, and the cat ward is the second door on your left, by the bed. Is that right?
    plan: ool cf cf cf rt cf cf cf lt cf cf iol
    goal: R-415
    kinds: [long, landmarks, names, ordinals, side-corridors, turns]
  - id: vet-06
    start: R-413
    instruction: Come out of the isolation ward and go right, back to the main corridor. Turn right there and the x-ray room is immediately on your left.
    plan: oor cf rt iol
    goal: R-408
    kinds: [names, side-corridors, turns]
  - id: vet-07
    start: R-405
    instruction: you go out from grooming on right side, walk back until waiting area and turn left in main corridor, office 508 is first door of left side after the lab
    plan: oor cf cf cf chl cf cf cf iol
    goal: O-508
    kinds: [non-native, lowercase, named-anchor, names, ordinals, halls]
  - id: vet-08
    start: R-412
    instruction: ok so when you come out of theatre two you wanna go left, that's the only way really cos it's the end, and then just keep walking, you go past the corridor that goes off on the left to the wards, keep going past the x-ray and the lab and all the vets' rooms, right down to the waiting area, go straight through it, don't turn off, and reception is the very last door on the right by the front doors
    plan: ool cf cf cf cf cf cf cf cf chs cf cf cf ior
    goal: O-501
    kinds: [spoken, long, lowercase, names, last, dead-end, halls, side-corridors]
  - id: vet-09
    start: O-503
    instruction: Exit the practice manager's office and turn left, no sorry, right. The staff room is the next door on your right.
    plan: oor cf ior
    goal: K-401
    kinds: [correction, next, names]
  - id: vet-10
    start: O-506
    instruction: Turn right out of Dr Mensah's room and take the first door on the right after the printer.
    plan: oor cf cf cf cf cf ior
    goal: B-403
    kinds: [landmarks, names, ordinals, side-corridors]
  - id: vet-11
    start: K-401
    instruction: Leave the staff room to the left. At the waiting area don't go right towards reception, go left up the main corridor, and Dr Hughes is the first door on your left.
    plan: ool cf cf chl cf iol
    goal: O-505
    kinds: [negation, names, ordinals, halls]
  - id: vet-12
    start: O-505
    instruction: Come out of Dr Hughes's room and turn left. Walk past four doors on your left and go into the fifth.
    plan: ool cf cf cf cf cf iol
    goal: R-409
    kinds: [high-ordinals, cardinals, ordinals, names, side-corridors]
  - id: vet-13
    start: O-516
    instruction: Could you show me the way to the dog kennels, please?
    plan: oor cf cf iol
    goal: R-414
    kinds: [goal-only, polite, names]
  - id: vet-14
    start: R-410
    instruction: you go out of recovery ward on the right side and walk to end of corridor, theatre 1 is in the left side at the end
    plan: oor cf iol
    goal: R-411
    kinds: [non-native, lowercase, names, dead-end, last]
  - id: vet-15
    start: B-404
    instruction: loo -> L, round the corner R, not 1st L, 2nd (512)
    plan: ool cf cf cf rt cf cf iol
    goal: O-512
    kinds: [terse, negation, ordinals, turns, names]
  - id: vet-16
    start: O-504
    instruction: ok so from 504 you come out right, then in the waiting area you go left, and then like walk past four doors on your left and it's the fifth one
    plan: oor cf cf chl cf cf cf cf cf iol
    goal: O-509
    kinds: [spoken, lowercase, cardinals, ordinals, high-ordinals, halls, side-corridors, names]
  - id: vet-17
    start: R-403
    instruction: From consulting room 3 go right and straight across the waiting area. It's the first door on the right after Dr Mensah's room.
    plan: oor cf cf chs cf cf ior
    goal: O-507
    kinds: [named-anchor, names, halls, ordinals]
  - id: vet-18
    start: R-406
    instruction: Leave the lab to the rihgt and go into the nexr door on your left.
    plan: oor cf iol
    goal: O-506
    kinds: [next, typos, names]
  - id: vet-19
    start: O-509
    instruction: the office opposite 509 pls
    plan: oio
    goal: O-510
    kinds: [across, goal-only, polite, lowercase, names, terse]
  - id: vet-20
    start: O-501
    instruction: Good morning! Would you be so kind as to take this bag of food to the feed kitchen? From reception you turn left, walk up through the waiting area and carry straight on up the main corridor. When you get to the corridor on your right, just past the dental suite, turn into it, and the feed kitchen is the second door on your right. Thank you very much.
    plan: ool cf cf cf chs cf cf cf cf rt cf cf ior
    goal: K-402
    kinds: [polite, long, names, ordinals, halls, side-corridors, turns]
  - id: vet-21
    start: O-514
    instruction: right um so come out of 514 and go right, down to the corner, then you go right again, and it's the second door on your right, the isolation ward
    plan: oor cf rt cf cf ior
    goal: R-413
    kinds: [spoken, lowercase, names, ordinals, turns]
  - id: vet-22
    start: O-513
    instruction: Theatre 1 please, quick.
    plan: oor cf cf rt cf cf cf cf iol
    goal: R-411
    kinds: [goal-only, names, polite, turns, side-corridors]
  - id: vet-23
    start: R-404
    instruction: Turn right out of the pharmacy and at the waiting area go left, sorry, right, towards the front doors. Consulting room 2 is the second door on your right.
    plan: oor cf chr cf cf ior
    goal: R-402
    kinds: [correction, names, ordinals, halls]
  - id: vet-24
    start: O-515
    instruction: "515 -> R, to the end, L, not the loo: head nurse"
    plan: oor cf iol
    goal: O-516
    kinds: [terse, negation, names, dead-end, last]
