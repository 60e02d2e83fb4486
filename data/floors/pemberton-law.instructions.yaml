map: pemberton-law.map.yaml
instructions:
  - id: lawf-01
    start: R-61
    instruction: From reception, turn left and go into the Oak room, second door on your left.
    plan: ool cf cf iol
    goal: R-63
    kinds: [simple, names, ordinals]
  - id: lawf-02
    start: R-62
    instruction: Please show the client from the waiting room to Ms Lindqvist's office - out of the waiting room turn right, and it's the fourth door on the right.
    plan: oor cf cf cf cf ior
    goal: O-66
    kinds: [polite, names, high-ordinals, ordinals]
  - id: lawf-03
    start: O-63
    instruction: server room?
    plan: oor cf cf cf cf lt cf cf cf cf iol
    goal: R-67
    kinds: [goal-only, terse, names, lowercase, turns]
  - id: lawf-04
    start: O-67
    instruction: Leave your office and turn right; at the corner turn left and the library is the second door on the left.
    plan: oor cf lt cf cf iol
    goal: R-65
    kinds: [turns, names, ordinals]
  - id: lawf-05
    start: O-61
    instruction: Ms Patel needs these files taken to Mr Reid. Come out of her office and turn left, walk all the way down past the Oak room and the toilets to the end, turn left at the corner and go along past the kitchen and the library, turn left again at the next corner and walk up the other side right to the end; Mr Reid's office is the last door on the right.
    plan: ool cf cf cf cf cf lt cf cf cf cf cf lt cf cf cf cf cf cf ior
    goal: O-80
    kinds: [long, turns, last, names]
  - id: lawf-06
    start: O-72
    instruction: R, R at corner, 2nd R
    plan: oor cf rt cf cf ior
    goal: R-66
    kinds: [terse, turns, ordinals]
  - id: lawf-07
    start: R-67
    instruction: Go straight across from the server room into IT.
    plan: oio
    goal: O-71
    kinds: [across, names, simple]
  - id: lawf-08
    start: K-61
    instruction: leave the kitchen, go left, and take the first door on the right after the water cooler
    plan: ool cf cf ior
    goal: O-70
    kinds: [landmarks, lowercase, ordinals, names]
  - id: lawf-09
    start: O-76
    instruction: Out of 76 go left - no, right - down to the corner, then right, and it's the first door on your right.
    plan: oor cf cf cf cf rt cf ior
    goal: R-67
    kinds: [correction, turns, ordinals, names]
  - id: lawf-10
    start: O-73
    instruction: Turn right out of office 73 and take the second door on the left after the Birch room.
    plan: oor cf cf cf iol
    goal: O-76
    kinds: [named-anchor, ordinals, names]
  - id: lawf-11
    start: O-80
    instruction: Mister Reid want coffee. You go out from his office to left side, go down all the corridor, in the corner turn right side, then the kitchen is in the end, on right side.
    plan: ool cf cf cf cf cf cf rt cf cf cf cf ior
    goal: K-61
    kinds: [non-native, turns, names, last]
  - id: lawf-12
    start: O-64
    instruction: Come out of 64, go left and into the first door on the right - the Oak room, not the toilets across from you.
    plan: ool cf ior
    goal: R-63
    kinds: [negation, names, ordinals]
  - id: lawf-13
    start: O-68
    instruction: leave office 68, turn right, go past two doors on your right and enter the next one
    plan: oor cf cf cf ior
    goal: O-71
    kinds: [cardinals, lowercase, names]
  - id: lawf-14
    start: R-68
    instruction: exit birch room trun left, walk to the end, the boardroom is the lsat door on you're left
    plan: ool cf cf cf cf iol
    goal: R-69
    kinds: [typos, last, dead-end, names, lowercase]
  - id: lawf-15
    start: O-66
    instruction: Could you take me to the Birch room, please?
    plan: oor cf cf lt cf cf cf cf cf lt cf cf iol
    goal: R-68
    kinds: [goal-only, polite, names, turns]
  - id: lawf-16
    start: O-65
    instruction: Come out of office 65, turn left and go into the next door on the left.
    plan: ool cf iol
    goal: R-64
    kinds: [next, simple, names]
  - id: lawf-17
    start: R-64
    instruction: so um you come out of the elm room and go right, like back up towards reception, and keep going, it's the, uh, fourth door on your right, that's Ms Patel's office
    plan: oor cf cf cf cf ior
    goal: O-61
    kinds: [spoken, high-ordinals, ordinals, names]
  - id: lawf-18
    start: O-77
    instruction: Exit office 77, turn right and go into 79.
    plan: oor cf ior
    goal: O-79
    kinds: [simple, names]
  - id: lawf-19
    start: O-62
    instruction: From Mr Okafor's office turn right, take the corner left, then the next corner left, and the Birch room is the second door on the left.
    plan: oor cf cf cf cf cf lt cf cf cf cf cf lt cf cf iol
    goal: R-68
    kinds: [turns, names, ordinals]
  - id: lawf-20
    start: R-65
    instruction: Leave the library, turn left, and at the corner go left; take the office just past the window, on your right.
    plan: ool cf cf cf lt cf cf cf ior
    goal: O-75
    kinds: [landmarks, turns, names]
  - id: lawf-21
    start: O-75
    instruction: turn right out of 75 and go to the dead end, the door on the right
    plan: oor cf cf cf ior
    goal: O-80
    kinds: [dead-end, lowercase, last, names]
  - id: lawf-22
    start: B-61
    instruction: toilets -> left, left at the corner, 4th on the right
    plan: ool cf cf cf lt cf cf cf cf ior
    goal: O-71
    kinds: [high-ordinals, ordinals, terse, turns, lowercase]
  - id: lawf-23
    start: O-79
    instruction: Go left out of 79; the first door on the left after Mr Adeyemi's office.
    plan: ool cf cf cf cf iol
    goal: O-73
    kinds: [named-anchor, ordinals, names]
  - id: lawf-24
    start: R-61
    instruction: where's the kitchen
    plan: ool cf cf cf cf cf cf lt cf iol
    goal: K-61
    kinds: [goal-only, lowercase, names, turns]
