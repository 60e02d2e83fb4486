# Instructions on openplan-office.map.yaml, each with its gold plan written by hand (data/floors/README.md).
map: openplan-office.map.yaml
instructions:
  - id: op-01
    start: R-531
    instruction: hi um can you take me to the server room
    plan: ool cf cf cf cf cf cf cf chs cf cf cf cf lt cf cf cf iol
    goal: R-540
    kinds: [spoken, lowercase, goal-only, names, long, halls, turns, side-corridors]
  - id: op-02
    start: O-524
    instruction: Would you mind showing me to Kilimanjaro? Thanks!
    plan: ool cf cf cf cf cf cf cf cf cf chs cf cf cf ior
    goal: R-533
    kinds: [polite, goal-only, names, halls, side-corridors]
  - id: op-03
    start: O-509
    instruction: print room pls
    plan: ool cf cf rt cf cf cf iol
    goal: R-534
    kinds: [terse, lowercase, goal-only, names, turns, side-corridors]
  - id: op-04
    start: R-536
    instruction: When you come out of Denali, turn right and walk up the short corridor past the toilets. At the top, turn right into the main corridor; you'll go past the print room and the coffee machine. Keep going straight through the open-plan area into the corridor on the far side. Walk past the water cooler and the vending machines, where a corridor goes off to the left; don't take it. Office 519 is on your right, opposite Annapurna, by the noticeboard.
    plan: oor cf cf cf rt cf cf cf cf chs cf cf cf cf cf cf ior
    goal: O-519
    kinds: [careful, long, turns, halls, side-corridors, negation, named-anchor, across, landmarks, names]
  - id: op-05
    start: O-511
    instruction: leave 511, turn left and take the sixht door on the right
    plan: ool cf cf cf cf cf cf cf ior
    goal: O-523
    kinds: [typos, lowercase, ordinals, high-ordinals, side-corridors]
  - id: op-06
    start: O-501
    instruction: Go out from office 501 and make right. You pass corridor of toilets on right side, kitchen is fifth door on right.
    plan: oor cf cf cf cf cf cf ior
    goal: K-51
    kinds: [non-native, side-corridors, ordinals, high-ordinals, names]
  - id: op-07
    start: O-505
    instruction: so go out right and straight through the open plan bit and then it's um the seventh door on your left i think office five twenty two
    plan: oor cf cf cf chs cf cf cf cf cf cf cf cf iol
    goal: O-522
    kinds: [spoken, lowercase, halls, after-turn, ordinals, high-ordinals, side-corridors, names]
  - id: op-08
    start: O-512
    instruction: Turn right out of office 512 and pass three doors on your left; go into the fourth, that's Annapurna.
    plan: oor cf cf cf cf cf iol
    goal: R-538
    kinds: [cardinals, ordinals, side-corridors, names]
  - id: op-09
    start: O-526
    instruction: out left, left at the end, past 2 doors on the left, in the 3rd
    plan: ool cf lt cf cf cf iol
    goal: O-520
    kinds: [terse, lowercase, turns, after-turn, cardinals, ordinals, side-corridors]
  - id: op-10
    start: O-514
    instruction: Could you go out of 514 to the left and take the first door on the right after the vending machines? Cheers.
    plan: ool cf cf ior
    goal: O-518
    kinds: [polite, landmarks, ordinals, side-corridors]
  - id: op-11
    start: O-503
    instruction: turn right out of 503, everest is the door by the plant on your left
    plan: oor cf iol
    goal: R-532
    kinds: [lowercase, landmarks, names, simple]
  - id: op-12
    start: O-507
    instruction: 507, L out, 1st R after the extinguisher = Everest
    plan: ool cf cf cf ior
    goal: R-532
    kinds: [terse, landmarks, ordinals, names, side-corridors]
  - id: op-13
    start: O-511
    instruction: Exit from office 511 and go left. After Matterhorn meeting room you count two doors on left, second one is office 517.
    plan: ool cf cf cf cf iol
    goal: O-517
    kinds: [non-native, named-anchor, ordinals, side-corridors, names]
  - id: op-14
    start: O-502
    instruction: Exit O-502, turn left and walk down the corridor. You want the door next to the kitchen on the same side, O-507.
    plan: ool cf cf cf cf ior
    goal: O-507
    kinds: [named-anchor, names, side-corridors]
  - id: op-15
    start: O-522
    instruction: go left out of 522, it's the office across from the board room
    plan: ool cf ior
    goal: O-524
    kinds: [lowercase, named-anchor, across, names]
  - id: op-16
    start: O-506
    instruction: across to 507
    plan: oio
    goal: O-507
    kinds: [terse, lowercase, across, names, simple]
  - id: op-17
    start: O-520
    instruction: Leave 520 to the right and walk towards the open plan. Ignore the hallway to the server room on your right; after it, office 512 is the third door on your left.
    plan: oor cf cf cf cf cf cf iol
    goal: O-512
    kinds: [negation, side-corridors, ordinals, names]
  - id: op-18
    start: R-534
    instruction: turn rihgt out of the print room, walk past kilimanjaro (not that one) and go into the next meeting room on you're right, everest
    plan: oor cf cf cf cf ior
    goal: R-532
    kinds: [typos, lowercase, negation, named-anchor, next, names, side-corridors]
  - id: op-19
    start: O-515
    instruction: Please turn right out of 515 and take the second... sorry, the third door on your right. Thanks.
    plan: oor cf cf cf cf ior
    goal: O-521
    kinds: [polite, correction, ordinals, side-corridors]
  - id: op-20
    start: O-504
    instruction: okay go out turn right and then the first right into the toilet corridor and it's the the second on the left uh no on the right
    plan: oor cf rt cf cf ior
    goal: O-509
    kinds: [spoken, lowercase, correction, turns, after-turn, ordinals, side-corridors]
  - id: op-21
    start: O-525
    instruction: Exit office 525, turn left, and enter the server room at the end of the corridor on your left.
    plan: ool cf cf iol
    goal: R-540
    kinds: [simple, names, last, dead-end]
  - id: op-22
    start: O-513
    instruction: Leave office 513, turn left and enter the first door on the left.
    plan: ool cf iol
    goal: O-512
    kinds: [simple, ordinals]
  - id: op-23
    start: WC-51
    instruction: out of the toilets go left and then the next door on your left
    plan: ool cf iol
    goal: O-508
    kinds: [lowercase, next]
  - id: op-24
    start: O-518
    instruction: Go out 518 to right and go until the end, board room is last door at left.
    plan: oor cf cf cf cf iol
    goal: R-539
    kinds: [non-native, last, dead-end, names]
  - id: op-25
    start: O-510
    instruction: leave 510, go up to the main corridor and turn rigth, go thru the open plan, then take the first left after it, 527 is the secnd door on the right
    plan: ool cf cf cf rt cf cf cf cf chs cf cf cf cf lt cf cf ior
    goal: O-527
    kinds: [typos, lowercase, long, turns, halls, side-corridors, after-turn, ordinals, names]
  - id: op-26
    start: K-51
    instruction: Come out of the kitchen and turn right, towards the open-plan area. Walk straight across the open-plan area to the corridor on the other side, and carry on past the water cooler. A little further on, by the vending machines, there's a corridor on your left; that's the one to the server room, so turn in there. The IT helpdesk is the second door on your left. If you reach the server room at the end, you've gone one door too far.
    plan: oor cf chs cf cf cf cf lt cf cf iol
    goal: O-528
    kinds: [careful, long, halls, turns, side-corridors, after-turn, ordinals, names]
  - id: op-27
    start: O-527
    instruction: Could you please go out of 527 to the left, turn left at the end of the corridor, then skip the first three doors on your left and go into the fourth one? Thanks!
    plan: ool cf cf lt cf cf cf cf iol
    goal: O-522
    kinds: [polite, turns, after-turn, cardinals, ordinals, high-ordinals, side-corridors]
  - id: op-28
    start: O-523
    instruction: Where is the Fuji room?
    plan: ool cf cf cf cf cf cf cf cf chs cf cf cf cf lt cf ior
    goal: R-535
    kinds: [goal-only, names, long, halls, turns, side-corridors]
