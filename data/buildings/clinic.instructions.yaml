# Ten instructions across the clinic's two storeys, each with its gold plan worked out by hand
# from the map before any translator read them (link steps: lift:1 rides the lift to level 1).
# `python scripts/storeys_check.py` measures the default answer on them (results/storeys/).
map: clinic.map.yaml
instructions:
  - id: clinic-1
    start: O-2
    instruction: Leave the office, turn left, and the lift is the first door on your left. Take it up to the first floor. Come out of the lift to the right and enter the ward, the second door on your left.
    plan: ool cf cf iol lift:1 oor cf cf iol
    goal: R-3
  - id: clinic-2
    start: K-1
    instruction: Exit the kitchen to the right, walk to the end of the corridor and turn left. The stairs are the second door on your left. Go up the stairs to the first floor, leave them to the right and enter x-ray, the first door on your left.
    plan: oor cf cf cf lt cf cf iol stairs:1 oor cf iol
    goal: R-4
  - id: clinic-3
    start: O-10
    instruction: Go out of office 10 and turn left. Go down the corridor and take the lift on your left down to the ground floor. When you get out, turn right; the kitchen is the first door on your left.
    plan: ool cf cf cf iol lift:0 oor cf iol
    goal: K-1
  - id: clinic-4
    start: O-6
    instruction: Take the lift to the first floor and go into office 13, straight across from the lift doors.
    plan: ool cf rt cf cf ior lift:1 oio
    goal: O-13
  - id: clinic-5
    start: O-14
    instruction: Leave office 14 to the right and take the lift on your right down to the ground floor. Leave the lift to the right and go into reception, the last door on your right.
    plan: oor cf cf ior lift:0 oor cf cf cf ior
    goal: R-1
  - id: clinic-6
    start: O-12
    instruction: Exit office 12 and turn left. Walk past the lift to the end of the hallway, turn left, and take the stairs on your left down to the ground floor. From the stairs, cross straight over into the pharmacy.
    plan: ool cf cf cf cf lt cf cf iol stairs:0 oio
    goal: R-2
  - id: clinic-7
    start: B-1
    instruction: Leave the bathroom, turn right, and take the lift on your left. Go up one floor. Out of the lift turn left, then take the first left at the junction; room 4 is the first door on the right.
    plan: oor cf cf iol lift:1 ool cf cf lt cf ior
    goal: R-4
  - id: clinic-8
    start: R-3
    instruction: Leave the ward to the right, follow the corridor to its end and turn left, then go downstairs by the stairs on your left. On the ground floor, exit the stairs to the right and go into office 5, the first door on your right.
    plan: oor cf cf cf cf lt cf cf iol stairs:0 oor cf ior
    goal: O-5
  - id: clinic-9
    start: O-3
    instruction: Cross the corridor into the lift and take it to the first floor. Exit to the right and go into the bathroom, the first door on your left.
    plan: oio lift:1 oor cf iol
    goal: B-2
  - id: clinic-10
    start: O-5
    instruction: Leave office 5 turning left; the stairs are the next door on your left. Take them up to level 1, come out to the right, walk to the end of the corridor and turn right. Office 15 is right there on your left.
    plan: ool cf iol stairs:1 oor cf cf rt iol
    goal: O-15
# The shortest plans across storeys, by hand: what `navplan route` must give.
routes:
  - {start: O-1, to: O-14, plan: oor cf cf cf iol lift:1 ool cf cf iol}
  - {start: O-6, to: x-ray, plan: oor cf iol stairs:1 oor cf iol}
  - {start: R-3, to: kitchen, plan: oor cf cf iol lift:0 oor cf iol}
  - {start: O-1, to: O-14, closed: [lift-A], plan: oor cf cf cf cf cf lt cf cf iol stairs:1 oor cf cf rt ior}
