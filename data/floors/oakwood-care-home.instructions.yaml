# Instructions on oakwood-care-home.map.yaml, each with its gold plan written by hand (data/floors/README.md).
# Register tags (careful, spoken, non-native, terse, polite, lowercase, typos) sit beside the
# content kinds. Goal-only requests carry the gold plan that is shortest from the start; they are
# tagged goal-only and names only, not with the turns or halls their plan happens to take.
map: oakwood-care-home.map.yaml
instructions:
  - id: oak-01
    start: R-104
    instruction: Leave room 104, turn right, and take the second door on the left.
    plan: oor cf cf iol
    goal: R-106
    kinds: [simple, names, ordinals]
  - id: oak-02
    start: R-112
    instruction: okay so uh from room one twelve you go out turn left and go round the corner and then the lounge is um the third door on the left
    plan: ool cf lt cf cf cf iol
    goal: R-131
    kinds: [names, turns, after-turn, ordinals, spoken, lowercase]
  - id: oak-03
    start: R-125
    instruction: out L, round the corner, 4th on L
    plan: ool cf rt cf cf cf cf iol
    goal: R-119
    kinds: [turns, after-turn, high-ordinals, ordinals, terse]
  - id: oak-04
    start: R-117
    instruction: Exit from room 117 and go to left, go until the end of corridor and turn to left, then room 125 is first on right side.
    plan: ool cf cf cf cf cf lt cf ior
    goal: R-125
    kinds: [names, turns, after-turn, ordinals, non-native]
  - id: oak-05
    start: R-116
    instruction: Could you please take Mrs Hale's tray to the dining room? Thanks a lot.
    plan: ool cf cf cf ior
    goal: R-132
    kinds: [goal-only, names, polite]
  - id: oak-06
    start: R-120
    instruction: When you come out of room 120, turn right and walk along the corridor towards the lounge end. You'll go past the opening to the garden corridor on your left; don't go down there. Keep going until you get to the nurses' station. The door on your right, just by the nurses' station, is the treatment room.
    plan: oor cf cf cf ior
    goal: R-133
    kinds: [landmarks, names, side-corridors, negation, careful]
  - id: oak-07
    start: R-102
    instruction: come out of 102 and trun rigth, then its the fifht door on you're right
    plan: oor cf cf cf cf cf ior
    goal: R-111
    kinds: [high-ordinals, ordinals, names, typos, lowercase]
  - id: oak-08
    start: R-132
    instruction: from the dining room go left, pass five doors on your left and go into the next one
    plan: ool cf cf cf cf cf cf iol
    goal: R-120
    kinds: [cardinals, next, names, side-corridors, lowercase]
  - id: oak-09
    start: R-131
    instruction: Leave the lounge and turn left. Walk past the treatment room; room 118 is the second door after it on the same side.
    plan: ool cf cf cf iol
    goal: R-118
    kinds: [named-anchor, names, ordinals, side-corridors]
  - id: oak-10
    start: R-119
    instruction: Exit room 119 and turn left. Take the first left, and the garden room is at the end on your left.
    plan: ool cf lt cf cf cf iol
    goal: R-134
    kinds: [turns, side-corridors, last, dead-end, names]
  - id: oak-11
    start: R-139
    instruction: so from the staff room you come out and go right and then um at the bottom you go through the day area and take the corridor off to the left and the chapel's the second door on your left
    plan: oor cf cf cf chl cf iol
    goal: R-140
    kinds: [halls, after-turn, ordinals, names, spoken, lowercase]
  - id: oak-12
    start: R-135
    instruction: laundry, thx
    plan: ool cf cf ior
    goal: R-137
    kinds: [goal-only, names, terse, lowercase]
  - id: oak-13
    start: R-128
    instruction: Go from room 128 straight across into the assisted bathroom.
    plan: oio
    goal: B-105
    kinds: [across, names, simple]
  - id: oak-14
    start: R-116
    instruction: Exit from room 116 to right side. Don't turn in the small corridor to garden, go straight until end of this corridor and go in last door on left.
    plan: oor cf cf cf cf cf iol
    goal: B-103
    kinds: [negation, side-corridors, last, names, non-native]
  - id: oak-15
    start: R-130
    instruction: leave room 130, go left and its the last door on the left before the corner
    plan: ool cf cf cf iol
    goal: R-125
    kinds: [last, names, lowercase]
  - id: oak-16
    start: R-101
    instruction: Come out of room 101 and turn left, and walk the whole length of this corridor down to the corner. Turn left there and follow the long corridor past the dining room, the lounge and the nurses' station, and past the little corridor to the garden room on your right, all the way to the far corner. Turn left again and go up the east corridor to the day area at the top. In the day area, take the corridor on your right; the conservatory is the last door on the left, at its end.
    plan: ool cf cf cf cf cf cf cf lt cf cf cf cf cf cf cf cf cf cf lt cf cf cf cf cf chr cf cf cf iol
    goal: R-142
    kinds: [long, turns, halls, last, dead-end, names, side-corridors, careful]
  - id: oak-17
    start: R-118
    instruction: I must to go to hairdresser. Where it is?
    plan: oor cf lt cf iol
    goal: R-135
    kinds: [goal-only, names, non-native]
  - id: oak-18
    start: R-109
    instruction: Turn right out of room 109 and walk past the fire extinguisher, then take the first door on your left after it.
    plan: oor cf cf iol
    goal: R-112
    kinds: [landmarks, ordinals, names]
  - id: oak-19
    start: R-131
    instruction: Hi, would you mind taking these towels to the laundry? Come out of the lounge and turn right - oh no, sorry, left - and take the first turning on your right. The laundry is the last door on the right down there. Thank you!
    plan: ool cf cf rt cf cf cf ior
    goal: R-137
    kinds: [correction, names, turns, side-corridors, last, dead-end, polite]
  - id: oak-20
    start: K-101
    instruction: go out of the kichen and turn left, the shower room is the next door on your rigth, oposite the lounge
    plan: ool cf ior
    goal: B-102
    kinds: [named-anchor, across, next, names, typos, lowercase]
  - id: oak-21
    start: R-106
    instruction: um can you just go out of one oh six turn right and it's the first one on the left
    plan: oor cf iol
    goal: R-105
    kinds: [simple, ordinals, names, spoken, lowercase]
  - id: oak-22
    start: O-106
    instruction: From office 106 at the end of the staff corridor, turn left and walk down into the day area. Go straight across it into the corridor ahead and follow it all the way down to the corner, then turn right along the long corridor with the dining room and the lounge. At the far end turn right again into the west wing. Keep going past the fire extinguisher and the armchair; room 103 is the sixth door on your right, just after the bathroom.
    plan: ool cf cf cf chs cf cf cf cf cf rt cf cf cf cf cf cf cf cf cf cf rt cf cf cf cf cf cf ior
    goal: R-103
    kinds: [long, turns, halls, after-turn, high-ordinals, ordinals, named-anchor, names, side-corridors, careful]
  - id: oak-23
    start: R-114
    instruction: 114 - out R, 1st R, to the end, L door
    plan: oor cf cf cf cf rt cf cf cf iol
    goal: R-134
    kinds: [turns, side-corridors, last, dead-end, names, terse]
  - id: oak-24
    start: R-124
    instruction: go out of 124 and turn left, go past 2 dors on you're left and its the 3rd one
    plan: ool cf cf cf iol
    goal: R-129
    kinds: [cardinals, ordinals, names, typos, lowercase]
  - id: oak-25
    start: R-132
    instruction: Could you please go out of the dining room, turn left and take the sixth door on your right? Thanks!
    plan: ool cf cf cf cf cf cf cf ior
    goal: R-122
    kinds: [high-ordinals, ordinals, names, side-corridors, polite]
  - id: oak-26
    start: R-121
    instruction: You are in room 121. Exit and enter in the room in front, the room 120.
    plan: oio
    goal: R-120
    kinds: [across, names, simple, non-native]
  - id: oak-27
    start: R-136
    instruction: out of the activity room turn left into the day area, then take the corridor on the right, no wait, straight on, and its the second door on the right
    plan: ool chs cf ior
    goal: O-104
    kinds: [correction, halls, after-turn, ordinals, names, lowercase]
  - id: oak-28
    start: R-122
    instruction: uh where's the treatment room
    plan: ool cf cf cf cf ior
    goal: R-133
    kinds: [goal-only, names, spoken, lowercase]
  - id: oak-29
    start: R-126
    instruction: Leave room 126 and turn left. Walk up past the clock and take the next door on your left after it, the activity room.
    plan: ool cf cf cf iol
    goal: R-136
    kinds: [landmarks, next, names]
  - id: oak-30
    start: R-134
    instruction: Exit the garden room, go up to the main corridor and turn right. It's the 4th door on your left, just past the fish tank.
    plan: oor cf cf cf rt cf cf cf cf iol
    goal: B-103
    kinds: [turns, after-turn, high-ordinals, ordinals, landmarks, side-corridors, names]
  - id: oak-31
    start: R-111
    instruction: From room 111 go left and go till end. Not the last room on right, the one on left.
    plan: ool cf cf cf cf cf iol
    goal: R-102
    kinds: [negation, last, dead-end, names, non-native]
  - id: oak-32
    start: R-129
    instruction: from room 129 head right, it's three doors down on your right
    plan: oor cf cf cf ior
    goal: R-124
    kinds: [cardinals, names, lowercase]
  - id: oak-33
    start: R-104
    instruction: 104 -> out R, L at corner, L at next corner, straight thru day area, 2nd L
    plan: oor cf cf cf cf cf cf lt cf cf cf cf cf cf cf cf cf cf lt cf cf cf cf cf chs cf cf iol
    goal: B-106
    kinds: [long, turns, halls, after-turn, ordinals, side-corridors, names, terse]
