# Instructions on st-marys-ward.map.yaml, each with its gold plan written by hand (data/floors/README.md).
map: st-marys-ward.map.yaml
instructions:
  - id: smw-01
    start: R-203
    instruction: Leave room 203, turn left and take the first door on your right; that's the bathroom.
    plan: ool cf ior
    goal: B-32
    kinds: [simple, names, ordinals]
  - id: smw-02
    start: R-202
    instruction: okay so come out of two oh two and go right um and then it's the sixth door on your left
    plan: oor cf cf cf cf cf cf iol
    goal: R-211
    kinds: [spoken, lowercase, names, ordinals, high-ordinals]
  - id: smw-03
    start: R-201
    instruction: "Come out of room 201 and turn left, so the window at the end is behind you. Walk the whole length of this corridor; you'll pass the fire extinguisher and then a big plant, just keep going. At the top it opens into the waiting area: go through it and bear right into the short corridor. The pharmacy is the first door on your left there, but that's not the one; the doctors' office is the next door on the left after it."
    plan: ool cf cf cf cf cf cf cf cf cf chr cf iol
    goal: O-245
    kinds: [careful, long, names, halls, after-turn, named-anchor, next, negation, ordinals]
  - id: smw-04
    start: K-32
    instruction: out of kitchen L, 3rd door R
    plan: ool cf cf cf ior
    goal: R-209
    kinds: [terse, names, ordinals]
  - id: smw-05
    start: R-216
    instruction: Go out from room 216 and make right, pass four doors in left side and enter in the next one.
    plan: oor cf cf cf cf cf cf iol
    goal: R-226
    kinds: [non-native, names, cardinals, next, side-corridors]
  - id: smw-06
    start: R-242
    instruction: Could you please take these notes to the ward manager's office? Thank you!
    plan: ool chl iol
    goal: O-241
    kinds: [polite, goal-only, names, halls]
  - id: smw-07
    start: R-229
    instruction: um okay i need to get to the pharmacy
    plan: oor cf cf cf cf cf cf cf cf cf lt cf cf cf cf ior
    goal: R-243
    kinds: [spoken, lowercase, goal-only, names, turns, side-corridors]
  - id: smw-08
    start: R-204
    instruction: Turn rigth out of 204 and walk passed the fire extinguiser, then its the secnod door on you're right.
    plan: oor cf cf cf cf cf ior
    goal: B-33
    kinds: [typos, names, landmarks, ordinals]
  - id: smw-09
    start: R-209
    instruction: From room 209 go straight across the corridor into 210.
    plan: oio
    goal: R-210
    kinds: [simple, names, across]
  - id: smw-10
    start: R-206
    instruction: Go out of 206 and turn to left, walk until the kitchen, the room opposite of kitchen is the one.
    plan: ool cf cf cf cf cf iol
    goal: R-214
    kinds: [non-native, names, named-anchor, across]
  - id: smw-11
    start: R-222
    instruction: Leave 222 and turn right. Take the first left, go all the way to the lifts at the end, and the porters' office is on your left.
    plan: oor cf lt cf cf cf iol
    goal: O-252
    kinds: [names, turns, side-corridors, dead-end, last, landmarks]
  - id: smw-12
    start: R-227
    instruction: Go left out of 227, then right into the lift corridor, and it's the first door on your left, no sorry, the second on your right.
    plan: ool cf cf rt cf cf ior
    goal: R-250
    kinds: [correction, names, turns, after-turn, side-corridors, ordinals]
  - id: smw-13
    start: R-219
    instruction: Come out of room 219 and turn left. Ignore the corridor to the lifts on your left and carry on; go into the third door on your left after it.
    plan: ool cf cf cf cf cf iol
    goal: R-228
    kinds: [names, negation, side-corridors, ordinals]
  - id: smw-14
    start: R-230
    instruction: leave room 230 turning left and go in the seventh door on the left
    plan: ool cf cf cf cf cf cf cf iol
    goal: R-218
    kinds: [lowercase, names, ordinals, high-ordinals, side-corridors]
  - id: smw-15
    start: R-215
    instruction: out L, skip 2 doors on the R, 3rd R
    plan: ool cf cf cf ior
    goal: R-222
    kinds: [terse, cardinals, ordinals]
  - id: smw-16
    start: R-210
    instruction: exit 210 and turn left, go to the end of the corridor and the last door on the left is 202
    plan: ool cf cf cf cf cf iol
    goal: R-202
    kinds: [lowercase, simple, names, last, dead-end]
  - id: smw-17
    start: R-249
    instruction: Would you mind bringing me to room 224, please?
    plan: ool cf lt cf iol
    goal: R-224
    kinds: [polite, goal-only, names, turns, side-corridors]
  - id: smw-18
    start: R-205
    instruction: Leave room 205 and turn left, heading up the ward away from the window. Walk right up to the top of the corridor and go through the waiting area, bearing right into the short corridor past the nurses' station. Follow that along to the corner and turn right into the east side. From the corner count the doors on your left; you want the fifth one. You'll pass the water cooler and then the opening to the lifts on your left; the opening isn't a door, so don't count it.
    plan: ool cf cf cf cf cf cf cf chr cf cf cf cf rt cf cf cf cf cf cf iol
    goal: R-224
    kinds: [careful, long, names, halls, turns, after-turn, ordinals, high-ordinals, side-corridors]
  - id: smw-19
    start: R-246
    instruction: come out of the relatves room and go rigth, at the corner trun right, then take the next dorr after room 217 on the same side
    plan: oor cf cf rt cf cf cf iol
    goal: R-219
    kinds: [typos, lowercase, names, turns, named-anchor, next]
  - id: smw-20
    start: R-242
    instruction: Could you pop across to the pharmacy for me? It's right opposite the nurses' station.
    plan: oio
    goal: R-243
    kinds: [polite, simple, names, across, named-anchor]
  - id: smw-21
    start: R-212
    instruction: Go out of 212 and turn right, down past the fire extinguisher. Not the first door on your left after it, the one after that.
    plan: oor cf cf cf cf cf iol
    goal: B-32
    kinds: [names, landmarks, negation, ordinals]
  - id: smw-22
    start: R-220
    instruction: so come out of two twenty and turn left uh no sorry turn right and um go down to the end and it's the last one on the right
    plan: oor cf cf cf cf cf cf ior
    goal: R-230
    kinds: [spoken, lowercase, correction, names, last, dead-end, side-corridors]
  - id: smw-23
    start: R-207
    instruction: sluice room pls
    plan: oor cf ior
    goal: R-240
    kinds: [terse, lowercase, polite, goal-only, names]
  - id: smw-24
    start: R-244
    instruction: Go out from treatment room to left, cross waiting area and go right side, nurse station is first door at your right.
    plan: ool chr ior
    goal: R-242
    kinds: [non-native, names, halls, after-turn, ordinals]
  - id: smw-25
    start: R-225
    instruction: turn left out of 225 and go up past the water cooler, then skip two doors on your left and go in the third
    plan: ool cf cf cf cf cf iol
    goal: R-216
    kinds: [lowercase, names, landmarks, cardinals, ordinals, side-corridors]
  - id: smw-26
    start: O-241
    instruction: Would you please head out of the ward manager's office, turn left, and go into the eighth door on your right? Thanks so much.
    plan: ool cf cf cf cf cf cf cf cf ior
    goal: R-203
    kinds: [polite, names, ordinals, high-ordinals]
  - id: smw-27
    start: R-248
    instruction: okay so out of the day room go left and then right at the corner and just keep going all the way down past the lift corridor to the very end and it's the last door on the left
    plan: ool cf rt cf cf cf cf cf cf cf cf cf iol
    goal: R-229
    kinds: [spoken, lowercase, names, turns, side-corridors, last, dead-end]
  - id: smw-28
    start: R-250
    instruction: "from on-call rm: L, R at end, all the way up, L at corner, thru waiting area L, 2nd R"
    plan: ool cf cf rt cf cf cf cf cf lt cf cf cf cf chl cf ior
    goal: R-214
    kinds: [terse, long, names, turns, halls, after-turn, ordinals, side-corridors]
  - id: smw-29
    start: R-201
    instruction: were is the stafff kitchen?
    plan: ool cf cf cf cf cf cf cf cf ior
    goal: K-32
    kinds: [typos, lowercase, goal-only, names]
  - id: smw-30
    start: R-206
    instruction: Come out of room 206 and turn left. Walk up past the fire extinguisher and keep going until you see the plant against the wall. Don't go into either of the rooms beside the plant; the one you want is the next door on the right after it, which is the staff kitchen. If you get to the waiting area you've gone too far.
    plan: ool cf cf cf cf cf ior
    goal: K-32
    kinds: [careful, long, names, landmarks, next, negation]
