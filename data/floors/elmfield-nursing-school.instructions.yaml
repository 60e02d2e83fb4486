map: elmfield-nursing-school.map.yaml
instructions:
  - id: nurs-01
    start: R-601
    instruction: pharmacology lab please
    plan: ool cf cf cf cf sp cf cf cf cf chr cf cf iol
    goal: R-612
    kinds: [goal-only, polite, names, turns, halls, side-corridors, lowercase]
  - id: nurs-02
    start: O-701
    instruction: Leave admissions, turn right, not left, and the cafe is the third door on your right.
    plan: oor cf cf cf ior
    goal: K-601
    kinds: [simple, negation, ordinals, names]
  - id: nurs-03
    start: R-605
    instruction: Go from seminar room A straight across to seminar room B.
    plan: oio
    goal: R-606
    kinds: [across, simple, names]
  - id: nurs-04
    start: O-704
    instruction: Turn left out of 704, go straight over the crossing, pass one door on your left and go into the next.
    plan: ool cf sp cf cf iol
    goal: K-602
    kinds: [cardinals, next, names, turns, side-corridors]
  - id: nurs-05
    start: K-601
    instruction: Come out of the cafe, turn rigth, left at the crosing; lecture theatre 2 is the secnd door on the left.
    plan: oor cf lt cf cf iol
    goal: R-604
    kinds: [typos, names, turns, side-corridors, ordinals]
  - id: nurs-06
    start: O-713
    instruction: Go left out of 713, at the foyer go left, and the anatomy lab is the door by the bed, on your right.
    plan: ool cf cf cf chl cf cf ior
    goal: R-610
    kinds: [landmarks, halls, names]
  - id: nurs-07
    start: O-709
    instruction: "709: L out, R at the crossing, 3rd R"
    plan: ool cf rt cf cf cf ior
    goal: O-716
    kinds: [terse, ordinals, turns, side-corridors, names]
  - id: nurs-08
    start: O-707
    instruction: Excuse me, I'm sorry to ask, but would you be able to take this bag of uniforms from office 707 to the changing room? Turn right when you come out, walk back to the crossing and turn left, then go straight up the corridor, past the staff kitchen, until you reach the skills foyer. Turn right there, and the changing room is the last door on your right, at the very end. Thank you so much.
    plan: oor cf cf cf lt cf cf cf cf chr cf cf cf ior
    goal: R-613
    kinds: [polite, long, names, turns, halls, side-corridors, last, dead-end]
  - id: nurs-09
    start: R-603
    instruction: You go out from lecture theatre one to right side. In the crossing you go straight, and the dean office is third door of left side, after seminar room A.
    plan: oor cf sp cf cf cf iol
    goal: O-710
    kinds: [non-native, named-anchor, names, turns, side-corridors, ordinals]
  - id: nurs-10
    start: R-611
    instruction: Turn right, I mean left, out of the community care flat, and it's the door by the sink on your right.
    plan: ool cf ior
    goal: O-720
    kinds: [correction, landmarks, names]
  - id: nurs-11
    start: O-708
    instruction: Go right out of 708, left at the crossing, and it's the fourth door on your right.
    plan: oor cf lt cf cf cf cf ior
    goal: R-601
    kinds: [high-ordinals, ordinals, names, turns, side-corridors]
  - id: nurs-12
    start: R-606
    instruction: erm so you come out of seminar room B, go right, and you pass one door on the left and then it's the next one, yeah?
    plan: oor cf cf iol
    goal: O-712
    kinds: [spoken, cardinals, next, names]
  - id: nurs-13
    start: O-712
    instruction: Turn right out of 712, pass the dean's office and one more door on your right, and go into the next.
    plan: oor cf cf cf ior
    goal: O-708
    kinds: [cardinals, named-anchor, next, names]
  - id: nurs-14
    start: O-718
    instruction: okay so from 718, right at the end of the labs corridor, you come out and go right, back to the foyer, and then right again, down the long corridor, past the toilets and the staff kitchen, all the way down to the crossing, and you just keep going straight over it, don't turn, and the library's the second door on your right, where the bookshelf is
    plan: oor cf cf cf chr cf cf cf cf sp cf cf ior
    goal: R-602
    kinds: [spoken, long, lowercase, names, halls, turns, side-corridors, ordinals, landmarks, negation]
  - id: nurs-15
    start: O-714
    instruction: tunr rigth out of 714, then rihgt at the foyer and the frist door on yuor left
    plan: oor cf cf cf chr cf iol
    goal: R-611
    kinds: [typos, lowercase, names, halls, ordinals]
  - id: nurs-16
    start: B-601
    instruction: Turn right, no, left out of the toilets, then right at the crossing, and the IT room is the fourth door on the right, the last one at the end.
    plan: ool cf cf cf rt cf cf cf cf ior
    goal: R-607
    kinds: [correction, high-ordinals, last, dead-end, ordinals, names, turns, side-corridors]
  - id: nurs-17
    start: O-716
    instruction: "716: L out, straight over the crossing, don't turn, 1st L"
    plan: ool cf cf cf sp cf iol
    goal: K-601
    kinds: [terse, negation, names, turns, side-corridors, ordinals]
  - id: nurs-18
    start: R-607
    instruction: wheres recepton
    plan: ool cf cf cf cf lt cf cf cf cf ior
    goal: R-601
    kinds: [goal-only, typos, lowercase, names, turns, side-corridors]
  - id: nurs-19
    start: R-608
    instruction: Please could you nip across from the simulation ward to the clinical skills lab?
    plan: oio
    goal: R-609
    kinds: [across, polite, names, simple]
  - id: nurs-20
    start: O-719
    instruction: 719 -> across, care flat
    plan: oio
    goal: R-611
    kinds: [across, terse, names, lowercase]
  - id: nurs-21
    start: R-609
    instruction: From clinical skills lab you go out on left side, you pass the foyer in straight line, and pharmacology lab is on your left hand, second door.
    plan: ool cf chs cf cf iol
    goal: R-612
    kinds: [non-native, names, halls, ordinals]
  - id: nurs-22
    start: O-703
    instruction: Come out of 703 to the right, left at the crossing, and it's the next door on your right after office 705.
    plan: oor cf cf lt cf cf ior
    goal: O-706
    kinds: [next, named-anchor, names, turns, side-corridors]
  - id: nurs-23
    start: O-702
    instruction: right, so, from 702 you come out and go left, sorry, no, right, right, towards the crossing, and at the crossing you go right as well, into the east corridor with the seminar rooms and the dean, and you keep going, it's the fourth door on your left, the very last one, right at the end, just past the dean's office, if you hit the wall you're there
    plan: oor cf cf cf rt cf cf cf cf iol
    goal: O-712
    kinds: [spoken, long, correction, high-ordinals, ordinals, last, dead-end, names, turns, side-corridors, lowercase]
  - id: nurs-24
    start: O-715
    instruction: Excuse me, where is the room for change clothes?
    plan: oor cf cf chr cf cf cf ior
    goal: R-613
    kinds: [goal-only, non-native, polite, names, halls]
