map: hartley-museum.map.yaml
instructions:
  - id: mus-01
    start: R-201
    instruction: Come out of the cloakroom, turn left, and the ticket office is the first door on your right.
    plan: ool cf ior
    goal: R-203
    kinds: [simple, names, ordinals]
  - id: mus-02
    start: R-203
    instruction: Leave the ticket office and turn right. Go straight across the Entrance Hall and take the second door on the left.
    plan: oor cf cf chs cf cf iol
    goal: R-211
    kinds: [halls, ordinals, names]
  - id: mus-03
    start: O-38
    instruction: where's first aid?
    plan: ool cf cf cf cf chl cf iol
    goal: R-205
    kinds: [goal-only, names, lowercase, halls]
  - id: mus-04
    start: R-202
    instruction: come out of the shop and turn right, at the entrance hall go right into the south gallery and go into room 37 on your left
    plan: oor cf cf cf chr cf cf cf cf iol
    goal: O-37
    kinds: [halls, names, lowercase]
  - id: mus-05
    start: O-31
    instruction: Exit Room 31 and turn left. Walk past the statue and enter the first door on the right after the bench.
    plan: ool cf cf cf cf ior
    goal: O-40
    kinds: [landmarks, ordinals, names]
  - id: mus-06
    start: O-40
    instruction: Leave room 40, turn right, go to the end of the gallery and turn left. The conservation lab is the first door on your left.
    plan: oor cf lt cf iol
    goal: R-206
    kinds: [turns, names, ordinals]
  - id: mus-07
    start: O-36
    instruction: R out, L at the end, 2nd L
    plan: oor cf cf cf lt cf cf iol
    goal: O-42
    kinds: [terse, turns, ordinals]
  - id: mus-08
    start: O-43
    instruction: Turn left out of room 43 and go into the fourth door on your right.
    plan: ool cf cf cf cf ior
    goal: O-52
    kinds: [high-ordinals, ordinals, names]
  - id: mus-09
    start: R-210
    instruction: From the library go left, turn right at the corner, pass three doors on your left and go into the next one.
    plan: ool cf cf rt cf cf cf cf iol
    goal: O-49
    kinds: [cardinals, turns, names]
  - id: mus-10
    start: O-33
    instruction: Go from room 33 straight across into room 34.
    plan: oio
    goal: O-34
    kinds: [across, names, simple]
  - id: mus-11
    start: K-32
    instruction: Out of the staff kitchen turn right - sorry, left - and go down to the Entrance Hall, then straight through it and all the way down; the cloakroom is the last door on the right.
    plan: ool cf cf chs cf cf cf ior
    goal: R-201
    kinds: [correction, halls, last, names]
  - id: mus-12
    start: O-44
    instruction: Leave room 44, turn right, and take the door on the left by the clock, not the one by the vase.
    plan: oor cf cf cf iol
    goal: O-49
    kinds: [negation, landmarks, names]
  - id: mus-13
    start: O-38
    instruction: ok so you're in room 38, right, you come out and you go left, like back towards where we came in, and you keep going until you get to the big entrance hall, and then you go right in the hall, don't go down to the exit, keep going up the little corridor past the library and at the corner you turn right into the north gallery and it's the, um, second door on your right
    plan: ool cf cf cf cf chr cf cf cf rt cf cf ior
    goal: O-46
    kinds: [spoken, long, halls, turns, ordinals, names, lowercase]
  - id: mus-14
    start: O-53
    instruction: Leave the director's office, turn left, cross the Rotunda straight into the north gallery and take the second door on your right after room 49.
    plan: ool cf cf chs cf cf cf cf ior
    goal: O-45
    kinds: [named-anchor, halls, ordinals, names]
  - id: mus-15
    start: R-207
    instruction: You go out from education room and turn to the right side, then in rotunda you go left side, and you go in the first door of left side.
    plan: oor cf cf chl cf iol
    goal: O-41
    kinds: [non-native, halls, ordinals, names]
  - id: mus-16
    start: O-41
    instruction: exit rom 41 and trun left, at the cornr trun rigth and go in the frist door on yuor left
    plan: ool cf cf rt cf iol
    goal: O-40
    kinds: [typos, lowercase, turns, ordinals, names]
  - id: mus-17
    start: O-50
    instruction: Could you please take me to the archive?
    plan: oor cf cf chs cf cf cf ior
    goal: R-209
    kinds: [goal-only, polite, names, halls]
  - id: mus-18
    start: K-31
    instruction: from the cafe go left to the very end of the corridor, the door on your right at the dead end
    plan: ool cf cf ior
    goal: R-209
    kinds: [dead-end, last, lowercase, names]
  - id: mus-19
    start: O-35
    instruction: come out of room 35 turn left and take the next door on your right
    plan: ool cf ior
    goal: O-38
    kinds: [next, lowercase, names]
  - id: mus-20
    start: O-54
    instruction: Exit the curator's office, turn left, in the Entrance Hall turn left into the south gallery and enter the last door on the left.
    plan: ool cf chl cf cf cf cf cf iol
    goal: O-39
    kinds: [last, halls, names]
  - id: mus-21
    start: O-47
    instruction: lecture theatre
    plan: ool cf cf cf chs cf cf cf iol
    goal: R-208
    kinds: [goal-only, terse, names, lowercase, halls]
  - id: mus-22
    start: R-205
    instruction: Hello! Would you mind taking these boxes of leaflets up to the library for me? When you leave first aid, turn right towards the hall, go straight through the Entrance Hall without turning and into the little west corridor, and the library is the first door on your left, just before the printer. Thanks a lot, the librarian is expecting them.
    plan: oor cf chs cf iol
    goal: R-210
    kinds: [polite, long, halls, names, landmarks]
  - id: mus-23
    start: O-42
    instruction: Turn right out of 42, at the corner turn right, and walk along the gallery to the statue; it's the door on your right by the statue.
    plan: oor cf cf rt cf cf cf cf ior
    goal: O-33
    kinds: [landmarks, turns]
  - id: mus-24
    start: R-208
    instruction: out of the lecture theatre go right, through the rotunda straight on into the north gallery, third door on your left
    plan: oor cf cf cf chs cf cf cf iol
    goal: O-48
    kinds: [halls, ordinals, lowercase, names]
