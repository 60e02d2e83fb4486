# Instructions on harbour-hotel-4.map.yaml, each with its gold plan written by hand (data/floors/README.md).
map: harbour-hotel-4.map.yaml
instructions:
  - id: hh4-01
    start: R-404
    instruction: Exit room 404 and turn right. Room 410 is the third door on your right.
    plan: oor cf cf cf ior
    goal: R-410
    kinds: [simple, names, ordinals]
  - id: hh4-02
    start: R-417
    instruction: Could you bring these towels down to the linen room, please?
    plan: oor cf cf cf cf rt cf cf cf chs ior
    goal: R-440
    kinds: [polite, goal-only, names, turns, side-corridors, halls, long]
  - id: hh4-03
    start: R-402
    instruction: okay so you come out of four oh two and turn right and then it's the uh ninth door on your left
    plan: oor cf cf cf cf cf cf cf cf cf cf iol
    goal: R-419
    kinds: [spoken, lowercase, names, ordinals, high-ordinals, side-corridors]
  - id: hh4-04
    start: R-420
    instruction: out L, skip 3 doors on L, next one
    plan: ool cf cf cf cf iol
    goal: R-412
    kinds: [terse, cardinals, next]
  - id: hh4-05
    start: R-401
    instruction: Go out from room 401 and make left, walk until the painting, then is second door on the right after painting.
    plan: ool cf cf cf cf cf cf cf cf cf ior
    goal: R-420
    kinds: [non-native, names, landmarks, ordinals, side-corridors]
  - id: hh4-06
    start: R-413
    instruction: trun left out of 413, its the dorr oposite room 419
    plan: ool cf cf cf ior
    goal: R-422
    kinds: [typos, lowercase, names, named-anchor, across]
  - id: hh4-07
    start: R-407
    instruction: Go from 407 straight across into 408.
    plan: oio
    goal: R-408
    kinds: [simple, names, across]
  - id: hh4-08
    start: R-406
    instruction: leave 406 going right and take the first left, room 423 is the first door on your left
    plan: oor cf cf cf lt cf iol
    goal: R-423
    kinds: [lowercase, names, turns, side-corridors, after-turn, ordinals]
  - id: hh4-09
    start: R-423
    instruction: Out of 423 turn left, go through the lift lobby and keep straight on; housekeeping is the first door on your right, sorry, on your left.
    plan: ool cf cf chs iol
    goal: O-439
    kinds: [names, halls, correction, after-turn, ordinals]
  - id: hh4-10
    start: R-443
    instruction: um can you take me to room four twenty four
    plan: ool cf cf cf chs cf cf cf lt cf cf cf cf cf cf ior
    goal: R-424
    kinds: [spoken, lowercase, goal-only, names, halls, turns, side-corridors, long]
  - id: hh4-11
    start: R-422
    instruction: "Leave room 422 and turn left, so the fire exit is behind you. Walk down the corridor: you'll pass a mirror and then a painting on the wall, and then the lift corridor opens on your right, across from room 412. Don't turn in there, just keep going. Once you're past the lift corridor and room 412, count the doors on your left: you want the fourth one. If you reach the window at the very end, you've gone one too far."
    plan: ool cf cf cf cf cf cf cf cf cf iol
    goal: R-404
    kinds: [careful, long, names, side-corridors, negation, named-anchor, ordinals, high-ordinals]
  - id: hh4-12
    start: R-410
    instruction: go out of 410 and turn left, it's the room right after the fire extinguisher on your left
    plan: ool cf cf iol
    goal: R-406
    kinds: [lowercase, names, landmarks, next]
  - id: hh4-13
    start: R-419
    instruction: Would you please head out of room 419 and turn right? Don't take the lift corridor, stay on this one, and go into the sixth door on your left. Thank you!
    plan: oor cf cf cf cf cf cf iol
    goal: R-410
    kinds: [polite, names, negation, side-corridors, ordinals, high-ordinals]
  - id: hh4-14
    start: R-416
    instruction: 416 -> R, to the end, last L
    plan: oor cf cf cf cf iol
    goal: R-421
    kinds: [terse, names, last, dead-end]
  - id: hh4-15
    start: R-408
    instruction: Exit 408 and turn right. Walk past two doors on the left, no, three doors, and go into the next one.
    plan: oor cf cf cf cf cf iol
    goal: R-415
    kinds: [names, correction, cardinals, next, side-corridors]
  - id: hh4-16
    start: R-424
    instruction: I want go to housekeeping, where is it?
    plan: ool cf cf cf cf cf cf rt cf cf cf chs iol
    goal: O-439
    kinds: [non-native, goal-only, names, turns, side-corridors, halls, long]
  - id: hh4-17
    start: R-403
    instruction: go out of 403 adn turn left, 416 is three dooors past 410 on the same sid
    plan: ool cf cf cf cf cf cf ior
    goal: R-416
    kinds: [typos, lowercase, names, named-anchor, cardinals, side-corridors]
  - id: hh4-18
    start: R-436
    instruction: Exit from luggage room to right, go through lobby of lifts, the second door at right side.
    plan: oor cf chs cf ior
    goal: B-44
    kinds: [non-native, names, halls, after-turn, ordinals]
  - id: hh4-19
    start: R-437
    instruction: Could you go out of the meeting room, turn right, go down to the main corridor and turn right there, then all the way to the end? It's the last room on the left, by the window. Thanks.
    plan: oor cf cf cf rt cf cf cf cf cf iol
    goal: R-402
    kinds: [polite, names, turns, side-corridors, last, dead-end, landmarks]
  - id: hh4-20
    start: R-418
    instruction: Come out of room 418 and turn left, heading back towards the lifts. Keep going past the lift corridor, which will be on your right; do not go up there. Carry on until you reach room 410 on your left. The room you want is the next one on the left after 410, that is room 408, by the fire extinguisher.
    plan: ool cf cf cf cf cf iol
    goal: R-408
    kinds: [careful, long, names, named-anchor, next, negation, side-corridors, landmarks]
  - id: hh4-21
    start: R-409
    instruction: guest laundry pls
    plan: ool cf lt cf ior
    goal: R-435
    kinds: [terse, lowercase, polite, goal-only, names, turns, side-corridors]
  - id: hh4-22
    start: R-415
    instruction: Exit room 415 to the right. Once you've passed the painting, skip two doors on your left and take the third.
    plan: oor cf cf cf cf iol
    goal: R-410
    kinds: [names, landmarks, cardinals, ordinals, side-corridors]
  - id: hh4-23
    start: R-401
    instruction: "from 401: L, 4th R.. no wait, 5th R"
    plan: ool cf cf cf cf cf ior
    goal: R-412
    kinds: [terse, correction, names, ordinals, high-ordinals]
  - id: hh4-24
    start: R-435
    instruction: out of the laundry go right through the lift lobby and all the way to the end, the last door on the right
    plan: oor cf cf chs cf cf cf ior
    goal: R-443
    kinds: [lowercase, names, halls, last, dead-end]
  - id: hh4-25
    start: R-442
    instruction: so from the store room you go right and uh back through the lift lobby and down to the main corridor and then you go left and it's the um third door on your left
    plan: oor cf cf chs cf cf cf lt cf cf cf iol
    goal: R-415
    kinds: [spoken, lowercase, names, halls, turns, after-turn, ordinals, long, side-corridors]
  - id: hh4-26
    start: R-421
    instruction: Leave room 421, turn right and go into the second door on your left.
    plan: oor cf cf iol
    goal: R-420
    kinds: [simple, names, ordinals]
  - id: hh4-27
    start: R-405
    instruction: Hiya, can you drop this off at 417? Turn left out of 405, it's the door on the left where the mirror is. Cheers!
    plan: ool cf cf cf cf cf cf cf iol
    goal: R-417
    kinds: [polite, names, landmarks, side-corridors]
  - id: hh4-28
    start: R-414
    instruction: Turn left out of 414, hang a right into the lift corridor, go through the lobby, and the staff room is the second door on the left.
    plan: ool cf rt cf cf cf chs cf iol
    goal: R-441
    kinds: [names, turns, side-corridors, halls, after-turn, ordinals, long]
