# The demo's five instructions (instructions.txt) on floor.json, each with its gold plan written
# by hand as the dataset's writers count (data/floors/README.md): `navplan demo` says which
# plans are exactly right, and `navplan evaluate --floors src/navplan/examples` scores them.
map: floor.json
instructions:
  - id: demo-1
    start: O-0
    instruction: Exit the office and turn left. Walk down the corridor and go into the kitchen on your right.
    plan: ool cf cf ior
    goal: K-0
    kinds: [names]
  - id: demo-2
    start: O-3
    instruction: Leave the office, turn left and at the next intersection turn left. Enter the second door on the right.
    plan: ool cf lt cf cf cf ior
    goal: O-7
    kinds: [ordinals, turns]
  - id: demo-3
    start: R-0
    instruction: Go out of the room and turn right. At the end of the hallway turn right, walk to the hall, cross it and enter the kitchen on your right.
    plan: oor cf rt cf cf cf cf chs cf ior
    goal: K-1
    kinds: [names, turns, halls]
  - id: demo-4
    start: K-0
    instruction: Exit the kitchen to the right and take the first left. The lab is the second door on your left.
    plan: oor cf cf lt cf cf iol
    goal: R-3
    kinds: [names, ordinals, turns]
  - id: demo-5
    start: O-12
    instruction: Leave office 12, turn left and go straight through the hall. Office 9 is the first door on your right.
    plan: ool cf cf cf chs cf cf ior
    goal: O-9
    kinds: [names, halls]
