# Instructions on twin-halls.map.yaml, each with its gold plan written by hand (data/floors/README.md).
map: twin-halls.map.yaml
instructions:
  - id: tw-01
    start: O-203
    instruction: Exit office 203 and turn left. Walk through the lobby and continue down the hallway on the other side. Enter office 212, the third door on the right.
    plan: ool cf cf cf chs cf cf cf ior
    goal: O-212
    kinds: [halls, ordinals, names]
  - id: tw-02
    start: O-212
    instruction: Leave office 212 to the left, walk into the lobby and take the hallway to the right. The bathroom is the second door on your left.
    plan: ool cf cf cf chr cf cf iol
    goal: B-21
    kinds: [halls, ordinals, names]
  - id: tw-03
    start: B-21
    instruction: Exit the bathroom and turn left. Cross the hall at the end and take the corridor to the left. Enter the lab, the third door on your left.
    plan: ool cf chl cf cf cf iol
    goal: lab-2a
    kinds: [halls, ordinals, names]
  - id: tw-04
    start: K-21
    instruction: Exit the kitchen and turn left. Walk to the hall, go straight across, and enter the last door on the left at the end of that corridor.
    plan: ool cf cf cf cf chs cf cf cf iol
    goal: R-23
    kinds: [halls, last]
  - id: tw-05
    start: O-236
    instruction: Exit office 236 to the left. At the hall take the left-hand corridor and follow it to the next hall, then bear left again. Enter the door on your left by the TV.
    plan: ool cf cf cf chl cf cf cf chl cf cf iol
    goal: O-209
    kinds: [halls, landmarks, long]
  - id: tw-06
    start: O-209
    instruction: Exit Office 209 and enter the office directly across the hallway.
    plan: oio
    goal: O-210
    kinds: [across, simple]
  - id: tw-07
    start: O-206
    instruction: Leave office 206 and turn right. Go into the lobby and take the hall on your left. Then at the next lobby go right; the second door on the left is office 233.
    plan: oor cf cf chl cf cf cf chr cf cf iol
    goal: O-233
    kinds: [halls, ordinals, names, long]
  - id: tw-08
    start: O-201
    instruction: Exit office 201 and turn left. Enter the kitchen, the second door on the left.
    plan: ool cf cf iol
    goal: K-20
    kinds: [ordinals, names, simple]
  - id: tw-09
    start: O-214
    instruction: exit 214 left and go all the way down, through the lobby, to the end of the corridor. the last room on the right.
    plan: ool cf cf cf cf chs cf cf cf cf ior
    goal: O-201
    kinds: [halls, last]
  - id: tw-10
    start: O-222
    instruction: Exit office 222 and turn right. Pass two doors on your left and go into the next one.
    plan: oor cf cf cf iol
    goal: O-227
    kinds: [cardinals]
  - id: tw-11
    start: O-224
    instruction: Come out of office 224 and go left. At the hall turn right, and the first door on your right is the bathroom.
    plan: ool cf cf chr cf ior
    goal: B-21
    kinds: [halls, ordinals, names]
  - id: tw-12
    start: O-216
    instruction: Exit office 216, turn right. At the hall bear right into the corridor; office 234 is the second door on your right.
    plan: oor cf cf chr cf cf ior
    goal: O-234
    kinds: [halls, ordinals, names]
  - id: tw-13
    start: O-202
    instruction: Go out and turn right, enter the bathroom next to the vase on your right.
    plan: oor cf cf cf ior
    goal: B-20
    kinds: [landmarks, names]
  - id: tw-14
    start: B-20
    instruction: Exit the bathroom to the left and go into the third door on your right.
    plan: ool cf cf cf ior
    goal: O-201
    kinds: [ordinals]
  - id: tw-15
    start: lab-2a
    instruction: Leave the lab and turn right. At the hall turn right, walk down to the next hall and turn left. Take the third door on the left.
    plan: oor cf cf cf chr cf cf cf chl cf cf cf iol
    goal: O-211
    kinds: [halls, ordinals, long]
  - id: tw-16
    start: O-231
    instruction: exit the offfice, trun right, at the hall go strait, the 4th door on the left
    plan: oor cf chs cf cf cf cf iol
    goal: O-227
    kinds: [typos, halls, ordinals]
  - id: tw-17
    start: O-208
    instruction: Exit 208 turning left, cross the lobby and continue along the corridor. Office 204 is the third door on your left.
    plan: ool cf chs cf cf cf iol
    goal: O-204
    kinds: [halls, ordinals, names]
  - id: tw-18
    start: O-227
    instruction: Exit office 227 and turn right. Cross the hall and go down the hallway to the right; at its end turn right into the west corridor and walk to its end. The last door on the right.
    plan: oor cf cf cf cf chr cf cf cf chr cf cf cf cf ior
    goal: O-201
    kinds: [halls, last, long]
  - id: tw-19
    start: O-218
    instruction: From office 218 turn left, go through the hall at the end and take the right-hand hallway. The kitchen is the second door on your right.
    plan: ool cf cf chr cf cf ior
    goal: K-20
    kinds: [halls, ordinals, names]
  - id: tw-20
    start: O-221
    instruction: Go out, turn left and take the first door on the right.
    plan: ool cf ior
    goal: O-224
    kinds: [simple, ordinals]
