map: harrow-court-house.map.yaml
instructions:
  - id: court-01
    start: O-301
    instruction: Come out of the enquiries desk and turn left. Go to the end, round the corner to the left, and it's the second door on your left.
    plan: ool cf cf cf cf cf lt cf cf cf iol
    goal: R-205
    kinds: [names, ordinals, turns, side-corridors]
  - id: court-02
    start: R-201
    instruction: which way to the jury room
    plan: oor cf cf cf cf cf lt cf cf cf cf iol
    goal: R-206
    kinds: [goal-only, names, lowercase, turns, side-corridors]
  - id: court-03
    start: R-202
    instruction: You leave from court 1 and you enter to the room of the front side, it is witness room.
    plan: oio
    goal: R-203
    kinds: [across, simple, names, non-native]
  - id: court-04
    start: O-302
    instruction: R out, L at the corner, R at the next corner, pass 2 doors on the R, in the 3rd
    plan: oor cf cf cf cf lt cf cf cf cf cf rt cf cf cf ior
    goal: O-312
    kinds: [terse, ordinals, cardinals, turns, side-corridors]
  - id: court-05
    start: O-303
    instruction: Could you please go out of office 303 to the right, turn left at the corner and right at the next corner, and then take the second door on the right after the staff kitchen? Thank you.
    plan: oor cf cf lt cf cf cf cf cf rt cf cf cf cf ior
    goal: O-313
    kinds: [polite, named-anchor, ordinals, names, turns, side-corridors]
  - id: court-06
    start: R-210
    instruction: ok so you're in consultation room one yeah, you come out and go right, like towards the main corridor, and at the end of that little corridor you go left, so you're heading up past court three and the jury room, keep going till it turns, it only turns one way, to the right, and then it's on your left, the law library, the fourth door on the left, just after the printer, you can't miss it honestly
    plan: oor cf lt cf cf cf rt cf cf cf cf iol
    goal: R-208
    kinds: [spoken, long, lowercase, names, turns, high-ordinals, ordinals, landmarks, side-corridors]
  - id: court-07
    start: O-306
    instruction: You go out from legal advisers and you turn to the left side. In the end of corridor you turn to right side, and court 2 is the first door in your right hand side.
    plan: ool cf rt cf ior
    goal: R-204
    kinds: [non-native, names, turns, ordinals]
  - id: court-08
    start: K-201
    instruction: exti the cafe adn turn lfet, at the corenr go left, then tkae the frist left into the little corirdor and go to the very end, custody is the lsat door on yuor left
    plan: ool cf cf lt cf cf lt cf cf cf iol
    goal: R-212
    kinds: [typos, names, turns, side-corridors, dead-end, last, ordinals, lowercase]
  - id: court-09
    start: O-305
    instruction: Turn left out of office 305. Not the ushers' door, the next one on your right.
    plan: ool cf cf ior
    goal: O-308
    kinds: [negation, named-anchor, next, names, side-corridors]
  - id: court-10
    start: R-203
    instruction: Come out of the witness room and trun left, sorry, rigth, then its the secnod door on the right, not the frist one.
    plan: oor cf cf ior
    goal: O-304
    kinds: [correction, typos, negation, ordinals, names]
  - id: court-11
    start: O-310
    instruction: 310 -> R, pass 2 on L, next L
    plan: oor cf cf cf iol
    goal: R-208
    kinds: [terse, cardinals, next, names]
  - id: court-12
    start: O-311
    instruction: right so from 311 you just go left and it's, er, the last one on the left, right at the end where it stops
    plan: ool cf cf iol
    goal: O-314
    kinds: [spoken, last, dead-end, names, lowercase]
  - id: court-13
    start: O-309
    instruction: From Judge Okafor's room, go across the corridor to the office opposite.
    plan: oio
    goal: O-310
    kinds: [across, simple, names]
  - id: court-14
    start: R-212
    instruction: take me to enquiries please
    plan: oor cf cf cf rt cf cf rt cf cf cf cf cf ior
    goal: O-301
    kinds: [goal-only, polite, names, lowercase, turns, side-corridors]
  - id: court-15
    start: O-304
    instruction: out of probation go right, then left round the corner, and its the first door on the left after the photo
    plan: oor cf lt cf cf cf cf iol
    goal: R-206
    kinds: [lowercase, landmarks, turns, ordinals, names, side-corridors]
  - id: court-16
    start: R-206
    instruction: Leave the jury room and go straight across to the toilets.
    plan: oio
    goal: B-202
    kinds: [across, simple, names]
  - id: court-17
    start: O-307
    instruction: Leave the ushers' office, turn right, no, left, and then take the first right into the custody corridor; the cells office is the second door on the right.
    plan: ool rt cf cf ior
    goal: O-315
    kinds: [correction, names, turns, side-corridors, ordinals]
  - id: court-18
    start: R-209
    instruction: Good morning. Would you be so kind as to take this file from the magistrates' retiring room down to victim support? When you come out, turn left and follow the corridor all the way to the corner, then go left. Keep walking past the jury room, court 3 and the custody corridor to the next corner, turn right there, and victim support is the fourth door on your left. Thank you very much.
    plan: ool cf cf cf cf cf lt cf cf cf cf cf rt cf cf cf cf iol
    goal: O-302
    kinds: [polite, long, names, turns, high-ordinals, ordinals, side-corridors]
  - id: court-19
    start: K-202
    instruction: staff kitchen, R out, last door R
    plan: oor cf cf cf ior
    goal: R-209
    kinds: [terse, last, names, dead-end]
  - id: court-20
    start: B-202
    instruction: um so from the toilets by the jury room you go left, down past the clerk's office, and then, um, the corridor on your left, no hang on, on your right, the little one, go in there, and consultation room 2 is the first door on the right, if you get to the cells office you've gone too far, it's before that, ok?
    plan: ool cf cf rt cf ior
    goal: R-211
    kinds: [spoken, correction, long, lowercase, names, turns, side-corridors, ordinals]
  - id: court-21
    start: R-204
    instruction: You exit from court 2 and you make right turn. You walk straight, the enquiries is the fourth door of right hand, in the end near the security.
    plan: oor cf cf cf cf ior
    goal: O-301
    kinds: [non-native, high-ordinals, ordinals, names, dead-end]
  - id: court-22
    start: R-205
    instruction: Turn left out of court 3, go right at the corner, and on the left go past the door by the printer, not that one, the next one.
    plan: ool cf cf rt cf cf cf cf iol
    goal: R-208
    kinds: [negation, landmarks, next, turns, names]
  - id: court-23
    start: R-201
    instruction: wheres the clerks offce
    plan: oor cf cf cf cf cf lt cf cf cf ior
    goal: O-308
    kinds: [goal-only, typos, names, lowercase, turns, side-corridors]
  - id: court-24
    start: B-201
    instruction: Turn left out of the toilets and go all the way round both corners, left and then right. After Judge Okafor's office, pass three doors on your left and take the next one.
    plan: ool cf cf cf cf lt cf cf cf cf cf rt cf cf cf cf cf iol
    goal: O-314
    kinds: [named-anchor, cardinals, next, turns, names, side-corridors]
