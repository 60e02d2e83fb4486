# Instructions on hillside-school.map.yaml, each with its gold plan written by hand (data/floors/README.md).
map: hillside-school.map.yaml
instructions:
  - id: hls-01
    start: R-114
    instruction: Exit room 114, turn right and go into the second door on the right.
    plan: oor cf cf ior
    goal: R-112
    kinds: [simple, names, ordinals]
  - id: hls-02
    start: R-120
    instruction: um hi where is the library
    plan: oor cf cf ior
    goal: R-161
    kinds: [spoken, lowercase, goal-only, names]
  - id: hls-03
    start: R-111
    instruction: Come out of room 111 and turn right, so the window is behind you. Walk along the main corridor past the toilets and take the first turning on your right; it's the corridor opposite the library. Go all the way down it to the entrance hall at the bottom, cross the hall and turn left into the east wing. The gym is the door at the very end of that wing, on your left.
    plan: oor cf cf cf cf cf rt cf cf cf cf chl cf cf cf iol
    goal: R-160
    kinds: [careful, long, names, turns, side-corridors, halls, last, dead-end]
  - id: hls-04
    start: R-162
    instruction: "music rm: out L, 6th door L"
    plan: ool cf cf cf cf cf cf iol
    goal: R-118
    kinds: [terse, names, ordinals, high-ordinals, side-corridors]
  - id: hls-05
    start: R-126
    instruction: Go out from classroom 126 and make left, pass five door on right side and enter in next.
    plan: ool cf cf cf cf cf cf ior
    goal: R-116
    kinds: [non-native, names, cardinals, next, side-corridors]
  - id: hls-06
    start: R-119
    instruction: come out of 119 turning right, go past the lockers and take the second door on the left after them
    plan: oor cf cf cf iol
    goal: R-124
    kinds: [lowercase, names, landmarks, ordinals]
  - id: hls-07
    start: R-118
    instruction: Leave 118, turn left and walk to the end. You want the classroom opposite the art room.
    plan: ool cf cf cf cf cf iol
    goal: R-127
    kinds: [names, named-anchor, across, dead-end, last]
  - id: hls-08
    start: R-129
    instruction: From room 129 just cross the corridor to room 128.
    plan: oio
    goal: R-128
    kinds: [simple, names, across]
  - id: hls-09
    start: R-174
    instruction: Could you show me the way to the staff room, please?
    plan: ool cf ior
    goal: R-164
    kinds: [polite, goal-only, names]
  - id: hls-10
    start: R-183
    instruction: wheres teh art rooom??
    plan: oor chr cf cf cf cf rt cf cf cf cf cf cf ior
    goal: R-172
    kinds: [typos, lowercase, goal-only, names, halls, turns, side-corridors, long]
  - id: hls-11
    start: R-116
    instruction: Turn left out of 116, then the first right, and it's the second, sorry, third door on your left.
    plan: ool cf rt cf cf cf iol
    goal: R-164
    kinds: [correction, names, turns, side-corridors, after-turn, ordinals]
  - id: hls-12
    start: R-113
    instruction: Exit 113 and turn left. Don't take the corridor on your right, stay in the main corridor; room 121 is the fourth door on your right.
    plan: ool cf cf cf cf cf ior
    goal: R-121
    kinds: [names, negation, side-corridors, ordinals, high-ordinals]
  - id: hls-13
    start: O-176
    instruction: Leave the deputy head's office and go left, straight across the entrance hall into the east wing; the door right after the canteen on the same side is the boys' changing room.
    plan: ool chs cf iol
    goal: R-184
    kinds: [names, halls, named-anchor, next]
  - id: hls-14
    start: R-172
    instruction: okay so from the art room you go out and turn left and then take the first left and uh it's like the fourth door on the left
    plan: ool cf cf cf cf cf cf lt cf cf cf cf iol
    goal: O-163
    kinds: [spoken, lowercase, names, turns, side-corridors, after-turn, ordinals, high-ordinals]
  - id: hls-15
    start: R-130
    instruction: out L, thru hall to the R, skip 2 doors L, take the 3rd
    plan: ool cf cf chr cf cf cf iol
    goal: R-180
    kinds: [terse, halls, after-turn, cardinals, ordinals]
  - id: hls-16
    start: R-117
    instruction: Would you go out of room 117, turn right, and take the last door on the right at the far end? Thanks!
    plan: oor cf cf cf cf cf cf cf ior
    goal: R-172
    kinds: [polite, names, last, dead-end, side-corridors]
  - id: hls-17
    start: R-114
    instruction: Exit 114 and head left past the lockers, then let two doors on the left go by and take the next one.
    plan: ool cf cf cf cf cf cf cf iol
    goal: R-125
    kinds: [names, landmarks, cardinals, next, side-corridors]
  - id: hls-18
    start: R-112
    instruction: trun left out of 112 and go down to the science lab, the classrom rigth after it on the same side is were you want to be
    plan: ool cf cf cf cf cf cf cf cf cf ior
    goal: R-126
    kinds: [typos, lowercase, names, named-anchor, next, side-corridors]
  - id: hls-19
    start: R-185
    instruction: I need go to the gym, which way is it?
    plan: oor cf cf iol
    goal: R-160
    kinds: [non-native, goal-only, names]
  - id: hls-20
    start: R-180
    instruction: "Leave room 180 and turn right, back towards the entrance hall. In the hall, turn left and go up the long corridor past the staff room. At the top, where it meets the main corridor, turn left. Now count the doors on your right, counting the library as the first, since it's right there at the corner: you want the fifth, room 112. You'll pass the toilets on your other side, that's fine."
    plan: oor cf cf cf chl cf cf cf cf lt cf cf cf cf ior
    goal: R-112
    kinds: [careful, long, names, halls, turns, after-turn, side-corridors, ordinals, high-ordinals]
  - id: hls-21
    start: R-121
    instruction: so leave one twenty one and go left no wait right and it's the um second door on your right
    plan: oor cf cf ior
    goal: L-171
    kinds: [spoken, lowercase, correction, names, ordinals]
  - id: hls-22
    start: R-164
    instruction: go left out of the staff room, through the hall to the right, and it's the next door on the left after reception
    plan: ool cf chr cf iol
    goal: R-178
    kinds: [lowercase, names, halls, named-anchor, next]
  - id: hls-23
    start: R-122
    instruction: 122 -> straight across, 123
    plan: oio
    goal: R-123
    kinds: [terse, lowercase, simple, names, across]
  - id: hls-24
    start: B-37
    instruction: Could you please go out of the boys' toilets, turn right, and find the seventh door on your right? It should be the science lab.
    plan: oor cf cf cf cf cf cf cf cf ior
    goal: L-171
    kinds: [polite, names, ordinals, high-ordinals, side-corridors]
  - id: hls-25
    start: R-115
    instruction: Exit 115 and turn left. Not the girls' toilets, the first door on your left; the boys' are the next one after them.
    plan: ool cf cf iol
    goal: B-37
    kinds: [names, negation, named-anchor, next, ordinals]
  - id: hls-26
    start: R-128
    instruction: Go out of 128 to right, at top make left, the door at water fountain on left side.
    plan: oor cf lt cf cf iol
    goal: R-115
    kinds: [non-native, names, turns, landmarks, side-corridors]
  - id: hls-27
    start: R-178
    instruction: turn left out of the meeting room and go to the end, it's the door on the left there
    plan: ool cf cf iol
    goal: R-180
    kinds: [lowercase, simple, names, dead-end, last]
  - id: hls-28
    start: R-127
    instruction: can you take me to room one twenty nine
    plan: oor cf cf cf cf cf cf lt cf ior
    goal: R-129
    kinds: [spoken, lowercase, goal-only, names, turns, side-corridors]
  - id: hls-29
    start: O-186
    instruction: Out of the PE office turn left, cross the hall and go right up the corridor, at the top turn right again, then it's the third door on your right. Thanks a lot!
    plan: ool cf cf chr cf cf cf cf rt cf cf cf ior
    goal: R-123
    kinds: [polite, long, names, halls, turns, after-turn, side-corridors, ordinals]
  - id: hls-30
    start: R-179
    instruction: hang a left out of the drama studio, straight over the hall, kitchen's the first door on your right
    plan: ool cf cf chs ior
    goal: K-33
    kinds: [lowercase, names, halls, after-turn, ordinals]
