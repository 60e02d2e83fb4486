map: brennan-works-offices.map.yaml
instructions:
  - id: fact-01
    start: O-601
    instruction: Leave reception, turn left, and the training room is the second door on your left.
    plan: ool cf cf iol
    goal: R-502
    kinds: [names, ordinals, simple]
  - id: fact-02
    start: R-501
    instruction: Out of the waiting room turn right and keep walking past the crossing. The quality office is the sixth door on your right.
    plan: oor cf cf cf cf cf cf cf ior
    goal: O-608
    kinds: [high-ordinals, ordinals, names, side-corridors]
  - id: fact-03
    start: O-617
    instruction: From marketing go left, straight over the main corridor, and the server room is the first door on your right.
    plan: ool cf sp cf ior
    goal: R-508
    kinds: [names, ordinals, turns, side-corridors]
  - id: fact-04
    start: O-601
    instruction: take me to the managing director
    plan: ool cf cf cf lt cf cf ior
    goal: O-618
    kinds: [goal-only, names, lowercase, turns, side-corridors]
  - id: fact-05
    start: O-623
    instruction: Turn left out of office 623, go to the end and turn left. The goods store is the first door on your right.
    plan: ool cf cf lt cf ior
    goal: R-514
    kinds: [names, ordinals, side-corridors, turns]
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
    kinds: [landmarks, names, ordinals]
  - id: fact-08
    start: R-510
    instruction: out of the test lab go right, right again at the end, and walk to the dead end. maintenance is on the right
    plan: oor cf cf rt cf cf ior
    goal: O-625
    kinds: [names, dead-end, last, turns, side-corridors, lowercase]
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
    instruction: turn lfet out of 609, its the secnod door on the rihgt after the qa lab
    plan: ool cf cf cf cf cf ior
    goal: O-615
    kinds: [typos, lowercase, named-anchor, ordinals, names, side-corridors]
  - id: fact-12
    start: O-626
    instruction: you exit from office 626 on left side, you go straight, you pass the corridor on left side, stores manager is the first door on left after it
    plan: ool cf cf iol
    goal: O-627
    kinds: [non-native, lowercase, names, ordinals, side-corridors]
  - id: fact-13
    start: O-602
    instruction: Would you please turn left out of office 602, walk past four doors on your left and go in the fifth? Thanks a lot.
    plan: ool cf cf cf cf cf cf cf iol
    goal: O-609
    kinds: [polite, cardinals, ordinals, high-ordinals, side-corridors, names]
  - id: fact-14
    start: O-610
    instruction: Turn left out of 610 and take the next corridor on your right. The archive is at the end on the right, by the vase.
    plan: ool cf rt cf cf ior
    goal: R-509
    kinds: [next, names, dead-end, last, landmarks, side-corridors, turns]
  - id: fact-15
    start: R-512
    instruction: despach?
    plan: oor cf cf cf cf ior
    goal: R-515
    kinds: [goal-only, typos, lowercase, names, side-corridors]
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
    instruction: From sales turn right, then left at the main corridor, and first aid is the third door on your right.
    plan: oor cf lt cf cf cf ior
    goal: R-503
    kinds: [names, ordinals, turns, side-corridors]
  - id: fact-19
    start: O-605
    instruction: Turn right out of office 605. Not the canteen, the next door on the left.
    plan: oor cf cf iol
    goal: O-607
    kinds: [negation, next, named-anchor, names]
  - id: fact-20
    start: O-618
    instruction: Good afternoon. I'm in the managing director's office and I've been asked to fetch something from the sample store, but I don't know this building at all. Could you please talk me through it? I believe I go out to the left, turn left at the main corridor and walk a fair way along it, past the canteen and the printer, then take the first corridor on the right, and the sample store is the second door on the left. Many thanks.
    plan: ool cf cf lt cf cf cf cf cf cf cf rt cf cf iol
    goal: R-511
    kinds: [polite, long, names, ordinals, turns, side-corridors]
  - id: fact-21
    start: K-502
    instruction: so from the tea point you come out right, walk down to the main corridor and go right, er no, left, sorry, and the drawing office is the second door on your left
    plan: oor cf cf lt cf cf iol
    goal: R-504
    kinds: [spoken, correction, lowercase, names, ordinals, turns, side-corridors]
  - id: fact-22
    start: O-603
    instruction: Exit 603 and turn right, then walk all the way to the end of the corridor. The shift supervisor is the last door on your right.
    plan: oor cf cf cf cf cf cf cf cf cf cf cf ior
    goal: O-615
    kinds: [last, dead-end, names, side-corridors]
  - id: fact-23
    start: O-627
    instruction: Out of the stores manager's office go right. At the window turn right, and the first door on your left is office 624.
    plan: oor cf rt cf iol
    goal: O-624
    kinds: [landmarks, names, ordinals, turns, side-corridors]
  - id: fact-24
    start: O-625
    instruction: wheres the canteen from here
    plan: ool cf cf lt cf cf cf lt cf cf cf cf cf ior
    goal: K-501
    kinds: [goal-only, lowercase, names, turns, side-corridors]
