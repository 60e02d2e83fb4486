map: city-library.map.yaml
notes:
  - "Held out (README.md): written blind, gold plans by hand before any model saw them."
instructions:
  - id: lib-01
    start: R-90
    instruction: "Leave the cloakroom, turn left and go into the first door on your left."
    plan: ool cf iol
    goal: B-80
    kinds: [simple, names, ordinals]
  - id: lib-02
    start: O-805
    instruction: "Could you please take me to the reception?"
    plan: ool cf cf cf cf iol
    goal: O-801
    kinds: [goal-only, polite, names, side-corridors]
  - id: lib-03
    start: R-90
    instruction: "Exit the cloakroom and turn left, then go up the corridor and enter the fifth door on your right."
    plan: ool cf cf cf cf cf cf ior
    goal: R-92
    kinds: [ordinals, high-ordinals, side-corridors, names]
  - id: lib-04
    start: O-801
    instruction: "Out of reception turn right. Walk past three doors on your left and go into the next one on the left."
    plan: oor cf cf cf cf iol
    goal: K-80
    kinds: [cardinals, next, names, side-corridors]
  - id: lib-05
    start: O-802
    instruction: "Head out of 802 turning right, take the first corridor on your right, and the reading room is the last door on the right."
    plan: oor cf rt cf cf ior
    goal: R-95
    kinds: [side-corridors, turns, last, names, ordinals]
  - id: lib-06
    start: B-80
    instruction: "Come out of the toilets and turn left. Take the second corridor on your right, then the second door on the left."
    plan: ool cf cf cf cf cf cf rt cf cf iol
    goal: R-97
    kinds: [side-corridors, ordinals, turns, names]
  - id: lib-07
    start: R-92
    instruction: "Turn left out of the study room. It's on your left side but not the first door, the one after that."
    plan: ool cf cf iol
    goal: O-805
    kinds: [negation, ordinals, names, side-corridors]
  - id: lib-08
    start: O-809
    instruction: "Exit the head librarian's office and turn right, no wait, left. Take the first corridor on your left and go all the way to the end, the quiet room is on the right."
    plan: ool cf lt cf cf cf ior
    goal: R-98
    kinds: [correction, side-corridors, turns, last, names, ordinals]
  - id: lib-09
    start: O-811
    instruction: "L out of 811, 3rd door R"
    plan: ool cf cf cf ior
    goal: O-807
    kinds: [terse, ordinals, names, side-corridors]
  - id: lib-10
    start: O-815
    instruction: "Go out of your office towards the main corridor and turn right there. Enter the first door on the right after the printer."
    plan: ool cf rt cf cf ior
    goal: O-804
    kinds: [landmarks, turns, side-corridors, ordinals]
  - id: lib-11
    start: K-80
    instruction: "ok so uh you come out of the kitchen and go right, like towards the entrance, and then um the cloakroom is the very last one on your right, just before the entrance"
    plan: oor cf cf cf cf ior
    goal: R-90
    kinds: [spoken, last, names, lowercase, side-corridors]
  - id: lib-12
    start: O-804
    instruction: "Go from office 804 into the room straight across the corridor."
    plan: oio
    goal: R-91
    kinds: [across, names, simple]
  - id: lib-13
    start: O-817
    instruction: "Leave 817 and walk back to the main corridor, turn right there. Go past the kitchen and take the second door on your left after it."
    plan: ool cf cf cf rt cf cf cf cf iol
    goal: O-802
    kinds: [named-anchor, turns, side-corridors, ordinals, names]
  - id: lib-14
    start: R-95
    instruction: "Hi! I need you to take something from the reading room to one of the offices at the far end of the building. When you leave the reading room, turn left and follow that short corridor back to the main one. Turn right there and keep walking north; you will pass a corridor on your left and then another on your right, don't take either of them. Keep going until the corridor ends, and the office is the last door on your left."
    plan: ool cf cf rt cf cf cf cf cf cf cf iol
    goal: O-810
    kinds: [long, side-corridors, turns, last, names]
  - id: lib-15
    start: O-806
    instruction: "turn rigth out of the ofice and take the frist door on ur left"
    plan: oor cf iol
    goal: O-807
    kinds: [typos, lowercase, ordinals, simple]
  - id: lib-16
    start: O-806
    instruction: "Turn right out of 806 and make an immediate left into the side corridor opposite; the stores are the second door on your left."
    plan: oor lt cf cf iol
    goal: R-96
    kinds: [side-corridors, turns, ordinals, names]
  - id: lib-17
    start: O-812
    instruction: "You go out from office 812 and turn to the left side. In the end of this small corridor you turn right and you walk until the printer. After the printer, the first door of right side, you go inside it."
    plan: ool cf rt cf cf cf ior
    goal: O-806
    kinds: [non-native, landmarks, turns, side-corridors, names, ordinals]
  - id: lib-18
    start: O-818
    instruction: "archive pls"
    plan: oor cf lt cf cf cf cf cf lt cf iol
    goal: R-94
    kinds: [goal-only, terse, lowercase, names, polite, turns, side-corridors]
  - id: lib-19
    start: O-801
    instruction: "From reception turn right and count the doors on your left: it's the 6th."
    plan: oor cf cf cf cf cf cf cf iol
    goal: O-808
    kinds: [ordinals, high-ordinals, side-corridors, names]
  - id: lib-20
    start: O-807
    instruction: "Exit left and go into the door on the right by the window."
    plan: ool cf cf ior
    goal: O-809
    kinds: [landmarks, simple, side-corridors]
  - id: lib-21
    start: O-814
    instruction: "Turn left out of 814 and walk to the dead end. Enter the door on your right there."
    plan: ool cf cf ior
    goal: O-817
    kinds: [dead-end, last, names]
  - id: lib-22
    start: R-93
    instruction: "Out of periodicals turn right and walk past the corridor on your left; the study room is the next door on your left."
    plan: oor cf cf iol
    goal: R-92
    kinds: [side-corridors, next, names]
  - id: lib-23
    start: B-81
    instruction: "Exit the toilets and turn left. At the main corridor turn left again and go into the fourth door on the left."
    plan: ool cf cf lt cf cf cf cf iol
    goal: O-810
    kinds: [ordinals, high-ordinals, turns, side-corridors, names]
  - id: lib-24
    start: O-812
    instruction: "Leave 812 to your left, at the main corridor turn right and take the first door on your left."
    plan: ool cf rt iol
    goal: O-803
    kinds: [turns, ordinals, side-corridors, names]
