# Instructions on crossing.map.yaml, each with its gold plan written by hand (data/floors/README.md).
map: crossing.map.yaml
instructions:
  - id: cx-01
    start: O-403
    instruction: Exit office 403 and turn left. Go straight through the intersection and enter the second door on your right.
    plan: ool cf cf cf sp cf cf ior
    goal: O-410
    kinds: [turns, ordinals]
  - id: cx-02
    start: O-402
    instruction: Go out of office 402 and turn right. At the crossing turn left and take the third door on your left.
    plan: oor cf cf cf cf lt cf cf cf iol
    goal: O-419
    kinds: [turns, ordinals]
  - id: cx-03
    start: R-43
    instruction: Leave the reception turning left, walk down the hallway and turn right at the crossing. Go into the kitchen on your left.
    plan: ool cf cf cf rt cf cf iol
    goal: K-40
    kinds: [names, turns]
  - id: cx-04
    start: R-41
    instruction: Exit the mail room to the left and go straight through the intersection. The bathroom is the second door on the left after the crossing.
    plan: ool cf cf cf cf cf iol
    goal: B-41
    kinds: [side-corridors, ordinals, names]
  - id: cx-05
    start: O-418
    instruction: Exit office 418 and turn left. Turn left at the crossing and enter the last door on the right.
    plan: ool cf cf lt cf cf cf ior
    goal: L-41
    kinds: [turns, last]
  - id: cx-06
    start: L-41
    instruction: Leave the lab and turn left. Walk straight across the intersection and go into office 405 on the right.
    plan: ool cf cf cf sp cf cf ior
    goal: O-405
    kinds: [turns, names]
  - id: cx-07
    start: O-414
    instruction: Exit 414 and turn right, go straight through the crossing, the third door on the right.
    plan: oor cf cf cf cf ior
    goal: R-43
    kinds: [ordinals, side-corridors]
  - id: cx-08
    start: O-409
    instruction: Exit office 409 and turn right. Go straight on past the crossing and take the fourth door on your right.
    plan: oor cf sp cf cf cf cf ior
    goal: O-401
    kinds: [ordinals, turns]
  - id: cx-09
    start: O-416
    instruction: Exit office 416 and turn left. Go straight over the intersection and walk to the end. Enter the mail room on the right.
    plan: ool cf cf cf cf ior
    goal: R-41
    kinds: [names, side-corridors, last]
  - id: cx-10
    start: O-417
    instruction: Leave office 417 and go straight into office 416 across the corridor.
    plan: oio
    goal: O-416
    kinds: [across, names, simple]
  - id: cx-11
    start: O-406
    instruction: Exit office 406, go right, at the crossing take a right, and enter the second door on your left.
    plan: oor cf rt cf cf iol
    goal: O-412
    kinds: [turns, ordinals]
  - id: cx-12
    start: B-40
    instruction: Exit the bathroom and turn left. Take the door at the end of the corridor on the left.
    plan: ool cf iol
    goal: O-411
    kinds: [simple, last]
  - id: cx-13
    start: O-401
    instruction: Go out of office 401 and turn left. Pass the fridge and enter the next door on the left.
    plan: ool cf cf cf iol
    goal: O-407
    kinds: [landmarks]
  - id: cx-14
    start: O-412
    instruction: Exit office 412 and turn right. Take the first left and walk to the end of the corridor. The last door on the left is office 402.
    plan: oor cf cf lt cf cf cf cf iol
    goal: O-402
    kinds: [turns, last, names]
  - id: cx-15
    start: O-419
    instruction: Exit 419 and turn right. Go down the hall and turn left at the crossing; the bathroom is the second door on the left, by the sink.
    plan: oor cf cf cf lt cf cf iol
    goal: B-40
    kinds: [turns, ordinals, landmarks, names]
  - id: cx-16
    start: K-40
    instruction: Exit the kitchen and go right. Cross the intersection and enter the third door on the left.
    plan: oor cf cf sp cf cf cf iol
    goal: O-411
    kinds: [turns, ordinals]
  - id: cx-17
    start: O-413
    instruction: exit the office adn turn left. go thru the intersecton and into the 3rd door on you're left
    plan: ool cf cf cf cf iol
    goal: B-41
    kinds: [typos, ordinals, side-corridors]
  - id: cx-18
    start: O-408
    instruction: Exit office 408 to the left and turn left at the intersection. Enter the second door on your right.
    plan: ool cf lt cf cf ior
    goal: O-413
    kinds: [turns, ordinals]
  - id: cx-19
    start: O-404
    instruction: exit and turn left, go into office 402 on the left at the end
    plan: ool cf iol
    goal: O-402
    kinds: [simple, names, last]
  - id: cx-20
    start: O-410
    instruction: Exit office 410 to the left and go straight across the intersection. Pass two doors on your left and take the third.
    plan: ool cf cf sp cf cf cf iol
    goal: O-404
    kinds: [cardinals, turns]
