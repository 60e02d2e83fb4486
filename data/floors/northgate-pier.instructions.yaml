map: northgate-pier.map.yaml
instructions:
  - id: air-01
    start: K-51
    instruction: Leave the café, turn left and go to gate 36.
    plan: ool cf cf cf ior
    goal: O-36
    kinds: [simple, names]
  - id: air-02
    start: R-51
    instruction: out of duty free turn right, 5th door on the right
    plan: oor cf cf cf cf cf cf ior
    goal: O-40
    kinds: [high-ordinals, ordinals, lowercase, side-corridors, names]
  - id: air-03
    start: O-31
    instruction: Exit gate 31, turn left, walk past the corridor to the toilets and take the second door on the left after it.
    plan: ool cf cf cf cf cf iol
    goal: O-41
    kinds: [side-corridors, landmarks, ordinals, names]
  - id: air-04
    start: O-38
    instruction: Turn left out of gate 38, then take the first corridor on your left; the prayer room is at the end on the left.
    plan: ool cf lt cf cf iol
    goal: R-54
    kinds: [side-corridors, turns, names, dead-end]
  - id: air-05
    start: O-47
    instruction: where is the pharmacy?
    plan: oor cf cf cf ior
    goal: R-52
    kinds: [goal-only, names, side-corridors, lowercase]
  - id: air-06
    start: O-49
    instruction: Leave gate 49, turn right, and go into the 3rd door on the right.
    plan: oor cf cf cf cf ior
    goal: R-52
    kinds: [ordinals, side-corridors, names]
  - id: air-07
    start: R-56
    instruction: from the lounge go right, at the main corridor turn left and go all the way to the end; last door on the left
    plan: oor cf lt cf cf cf iol
    goal: O-49
    kinds: [last, turns, side-corridors, lowercase, names]
  - id: air-08
    start: O-32
    instruction: Exit gate 32 to the right, pass four gates on your left, then go in the next one.
    plan: oor cf cf cf cf cf iol
    goal: O-41
    kinds: [cardinals, side-corridors, names]
  - id: air-09
    start: R-58
    instruction: right so come out of lost property, go left back to the big corridor, then left again, like back towards security, and keep walking, gate 42's on your right, no sorry on your left, yeah gate 42
    plan: ool cf lt cf cf cf cf iol
    goal: O-42
    kinds: [spoken, correction, names, turns, side-corridors, lowercase]
  - id: air-10
    start: O-51
    instruction: L, R at main corridor, 3rd L
    plan: ool cf rt cf cf cf iol
    goal: O-40
    kinds: [terse, turns, ordinals, side-corridors]
  - id: air-11
    start: O-36
    instruction: Come out of gate 36, turn right, and go into the gate on your right by the water cooler.
    plan: oor cf cf cf ior
    goal: O-40
    kinds: [landmarks, side-corridors, names]
  - id: air-12
    start: O-44
    instruction: Could you please take this to the staff room? Turn right out of gate 44, take the next corridor on the left, and the staff room is at the end on the right. Thank you!
    plan: oor cf lt cf cf ior
    goal: R-57
    kinds: [polite, side-corridors, turns, names, next, dead-end]
  - id: air-13
    start: B-52
    instruction: Please you exit from the toilet of baby and go to left, after you turn to right in big corridor and you walk until the gate 46, it is on right hand.
    plan: ool cf rt cf cf cf cf cf ior
    goal: O-46
    kinds: [non-native, turns, names, side-corridors]
  - id: air-14
    start: O-45
    instruction: Leave gate 45, turn right, and go into gate 44 - it's on your left, opposite the pharmacy, not the one before it.
    plan: oor cf cf iol
    goal: O-44
    kinds: [negation, names, side-corridors, landmarks]
  - id: air-15
    start: K-51
    instruction: I've just come through security with a coffee from the café. Go out of the café and turn left up the pier, keep walking straight past the toilets corridor on your right, past the water cooler, past the pharmacy and past the corridor to the lounge on your left, and then carry on until gate 47, which is on your left just before the corridor to lost property on the right.
    plan: ool cf cf cf cf cf cf cf cf cf cf cf iol
    goal: O-47
    kinds: [long, landmarks, side-corridors, names]
  - id: air-16
    start: O-35
    instruction: go from gate 35 straight across to gate 36
    plan: oio
    goal: O-36
    kinds: [across, names, simple, lowercase]
  - id: air-17
    start: R-55
    instruction: take me to lost property pls
    plan: ool cf cf rt cf cf cf cf cf cf cf rt cf ior
    goal: R-58
    kinds: [goal-only, names, terse, lowercase, side-corridors, turns]
  - id: air-18
    start: O-40
    instruction: exit gate 40 go rigth, then teh frist corridor on ur right, lost proprety is on teh right
    plan: oor cf cf cf cf cf rt cf ior
    goal: R-58
    kinds: [typos, lowercase, side-corridors, turns, names, ordinals]
  - id: air-19
    start: O-42
    instruction: Turn right out of gate 42 and walk to the end of the pier, by the window; the door on your left at the end.
    plan: oor cf cf cf cf cf iol
    goal: O-49
    kinds: [dead-end, last, landmarks, side-corridors]
  - id: air-20
    start: O-33
    instruction: Out of gate 33 turn left; it's the second door on the right after the pharmacy.
    plan: ool cf cf cf cf cf cf cf cf ior
    goal: O-48
    kinds: [named-anchor, ordinals, side-corridors, names]
  - id: air-21
    start: O-48
    instruction: leave gate 48, turn left, and take the next door on your right
    plan: ool cf cf ior
    goal: R-52
    kinds: [next, side-corridors, lowercase, names]
  - id: air-22
    start: B-51
    instruction: Leave the toilets, turn left and go into first aid on your right.
    plan: ool cf ior
    goal: R-55
    kinds: [simple, names, dead-end]
  - id: air-23
    start: K-51
    instruction: cafe -> left, 6th door on the right
    plan: ool cf cf cf cf cf cf cf ior
    goal: O-42
    kinds: [high-ordinals, ordinals, terse, side-corridors, lowercase, names]
  - id: air-24
    start: K-52
    instruction: Exit the staff kitchen, turn right, at the main corridor turn left, then take the first right; the toilets are on your left.
    plan: oor cf cf lt cf cf rt cf iol
    goal: B-53
    kinds: [turns, side-corridors, names, ordinals]
