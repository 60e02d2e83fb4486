map: brennan-works-offices.map.yaml
instructions:
  - id: fact-01
    start: O-601
    instruction: Leave reception, turn left, and the training room is the next door on your left after 602.
    plan: ool cf cf iol
    goal: R-502
    kinds: [names, simple, named-anchor, next]
  - id: fact-02
    start: R-501
    instruction: Out of the waiting room turn right and keep walking past the crossing, don't turn there. The quality office is the sixth door on your right.
    plan: oor cf cf cf cf cf cf cf ior
    goal: O-608
    kinds: [high-ordinals, negation, ordinals, names, side-corridors]
  - id: fact-03
    start: O-617
    instruction: from marketing you go to left side, you cross the main corridor straight, server room is first door on right side
    plan: ool cf sp cf ior
    goal: R-508
    kinds: [non-native, lowercase, names, ordinals, turns, side-corridors]
  - id: fact-04
    start: O-601
    instruction: take me to the managing director
    plan: ool cf cf cf lt cf cf ior
    goal: O-618
    kinds: [goal-only, names, lowercase, turns, side-corridors]
  - id: fact-05
    start: O-623
    instruction: right so out of 623 you turn left, go down to the end, it's a T, you go left and the goods store is the first one on your right
    plan: ool cf cf lt cf ior
    goal: R-514
    kinds: [spoken, names, ordinals, side-corridors, turns]
  - id: fact-06
    start: O-604
    instruction: Payroll to 605, the door straight opposite.
    plan: oio
    goal: O-605
    kinds: [across, names, terse, simple]
  - id: fact-07
    start: O-607
    instruction: Go right out of health and safety and take the first door on your left after the clock.
    plan: oor cf cf iol
    goal: O-605
    kinds: [landmarks, names, ordinals, simple]
  - id: fact-08
    start: R-510
    instruction: you come out from test lab on right side, at the end again right, you walk until dead end, maintenance is on right side
    plan: oor cf cf rt cf cf ior
    goal: O-625
    kinds: [non-native, names, dead-end, last, turns, side-corridors, lowercase]
  - id: fact-09
    start: O-620
    instruction: Exit accounts to the right, no, to the left, walk up and cross the main corridor, don't turn. Sales is the first door on the left.
    plan: ool cf cf sp cf iol
    goal: O-616
    kinds: [correction, negation, names, ordinals, turns, side-corridors]
  - id: fact-10
    start: R-506
    instruction: right so you come in off the shop floor and you go right, and it's a long walk, you go past the little corridor on the left that goes down to the workshops and past the one on the right with purchasing in it, keep going past the canteen and payroll, and then there's like a crossroads, you turn left there and IT is the first door on your left
    plan: oor cf cf cf cf cf cf cf cf cf cf lt cf iol
    goal: O-619
    kinds: [spoken, long, names, ordinals, turns, side-corridors]
  - id: fact-11
    start: O-609
    instruction: turn lfet out of 609, its the secnod door on the rihgt after the qa lab, the last one at the end
    plan: ool cf cf cf cf cf ior
    goal: O-615
    kinds: [typos, lowercase, named-anchor, ordinals, names, dead-end, last, side-corridors]
  - id: fact-12
    start: O-626
    instruction: you exit from office 626 on left side, you go straight, you pass the corridor on left side, stores manager is the first door on left after it
    plan: ool cf cf iol
    goal: O-627
    kinds: [non-native, lowercase, names, ordinals, side-corridors]
  - id: fact-13
    start: O-602
    instruction: Hello! I'm new here and I've got a parcel for the office by the printer, but I can't remember which door it is. Would you please turn left out of office 602, walk past four doors on your left, past the crossing and the little corridor too, and go in the fifth one? I'm told it's the one where the printer is. Thanks a lot, you're a star.
    plan: ool cf cf cf cf cf cf cf iol
    goal: O-609
    kinds: [polite, long, landmarks, cardinals, ordinals, high-ordinals, side-corridors, names]
  - id: fact-14
    start: O-610
    instruction: Turn left out of 610 and take the next corridor on your right. The archive is at the end on the right, by the vase.
    plan: ool cf rt cf cf ior
    goal: R-509
    kinds: [next, names, dead-end, last, landmarks, side-corridors, turns]
  - id: fact-15
    start: B-504
    instruction: despach?
    plan: oio
    goal: R-515
    kinds: [goal-only, across, typos, lowercase, names]
  - id: fact-16
    start: O-613
    instruction: R out, 1st L, 1st R
    plan: oor cf lt cf ior
    goal: R-510
    kinds: [terse, ordinals, turns, side-corridors]
  - id: fact-17
    start: O-621
    instruction: "purchasing: go over to the office across the corridor"
    plan: oio
    goal: O-622
    kinds: [across, names, lowercase, simple]
  - id: fact-18
    start: O-616
    instruction: From sales trun right, then left at the main corridor; pass two doors on your rihgt and first aid is the third.
    plan: oor cf lt cf cf cf ior
    goal: R-503
    kinds: [typos, cardinals, names, ordinals, turns, side-corridors]
  - id: fact-19
    start: O-605
    instruction: "605: R out, not canteen, next L"
    plan: oor cf cf iol
    goal: O-607
    kinds: [terse, negation, next, named-anchor, names]
  - id: fact-20
    start: O-618
    instruction: Good afternoon. I'm in the managing director's office and I've been asked to fetch something from the sample store, but I don't know this building at all. Could you please talk me through it? I believe I go out to the left, turn left at the main corridor and walk a fair way along it, past the canteen and the printer, then after the printer take the next corridor on the right, and the sample store is the next door on the left after office 623. Many thanks.
    plan: ool cf cf lt cf cf cf cf cf cf cf rt cf cf iol
    goal: R-511
    kinds: [polite, long, names, named-anchor, next, ordinals, turns, side-corridors]
  - id: fact-21
    start: K-502
    instruction: so from the tea point you come out right, walk down to the main corridor and go right, er no, left, sorry, and the drawing office is the second door on your left
    plan: oor cf cf lt cf cf iol
    goal: R-504
    kinds: [spoken, correction, lowercase, names, ordinals, turns, side-corridors]
  - id: fact-22
    start: O-603
    instruction: Good morning, I'm from the agency and I'm due to meet the shift supervisor at nine, and reception told me to exit 603 and turn right, then walk all the way along the corridor past the crossing and both side corridors to the very end. The shift supervisor is the ninth door on your right, the last one before the shop floor doors, she said.
    plan: oor cf cf cf cf cf cf cf cf cf cf cf ior
    goal: O-615
    kinds: [long, last, dead-end, high-ordinals, ordinals, names, side-corridors]
  - id: fact-23
    start: O-627
    instruction: Out of the stores manager's office go left, no, right. At the window turn right, and the first door on your left is office 624.
    plan: oor cf rt cf iol
    goal: O-624
    kinds: [correction, landmarks, names, ordinals, turns, side-corridors]
  - id: fact-24
    start: O-625
    instruction: wheres the canteen from here
    plan: ool cf cf lt cf cf cf lt cf cf cf cf cf ior
    goal: K-501
    kinds: [goal-only, lowercase, names, turns, side-corridors]
