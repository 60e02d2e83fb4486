map: quayside-offices.map.yaml
notes:
  - "Held out (README.md): written blind, gold plans by hand before any model saw them."
instructions:
  - id: off-01
    start: O-861
    instruction: "Exit reception, turn left, and go into the second door on the left."
    plan: ool cf cf iol
    goal: K-82
    kinds: [simple, ordinals, names]
  - id: off-02
    start: O-862
    instruction: "printer room please"
    plan: oor cf cf cf cf lt cf ior
    goal: R-124
    kinds: [goal-only, names, polite, lowercase, turns, side-corridors]
  - id: off-03
    start: O-864
    instruction: "Leave 864 turning right, follow the corridor round the corner to the left and take the third door on your right."
    plan: oor cf cf cf cf cf cf lt cf cf cf ior
    goal: R-122
    kinds: [turns, ordinals, side-corridors, names]
  - id: off-04
    start: O-867
    instruction: "Turn right out of 867 and walk past the little corridor on your left; the meeting room is the first door on your right after it."
    plan: oor cf cf ior
    goal: R-121
    kinds: [side-corridors, landmarks, names, ordinals]
  - id: off-05
    start: O-863
    instruction: "Go left out of your office and take the first corridor on your left. Go to the end of that corridor, it's the door on the left."
    plan: ool cf cf cf lt cf cf iol
    goal: O-879
    kinds: [dead-end, turns, side-corridors, last, ordinals]
  - id: off-06
    start: O-868
    instruction: "Turn left out of 868 and then immediately right into the short corridor; the printer room is the first door on your right."
    plan: ool rt cf ior
    goal: R-124
    kinds: [turns, side-corridors, names, ordinals]
  - id: off-07
    start: O-870
    instruction: "From IT support go right, sorry, left, round the corner, and enter the toilets on the right."
    plan: ool cf lt cf cf ior
    goal: B-85
    kinds: [correction, turns, names]
  - id: off-08
    start: O-872
    instruction: "Leave 872 and turn left; take the second door on the right after the boardroom."
    plan: ool cf cf cf cf ior
    goal: O-877
    kinds: [named-anchor, ordinals, names]
  - id: off-09
    start: O-875
    instruction: "Exit to the right and take the last door on your left before the corner."
    plan: oor cf cf cf iol
    goal: O-873
    kinds: [last]
  - id: off-10
    start: R-123
    instruction: "right so you come out of the stores and go, er, right, and walk all the way up to the corner and turn right there, then just keep going, past the printer, past the kitchen, and reception is the very last door on your right at the end, where the lifts are"
    plan: oor cf cf cf cf cf rt cf cf cf cf cf cf cf ior
    goal: O-861
    kinds: [spoken, turns, last, names, side-corridors, lowercase]
  - id: off-11
    start: O-880
    instruction: "Exit 880, walk to the main corridor, turn right and pass two doors on your right, then enter the third."
    plan: ool cf cf rt cf cf cf ior
    goal: O-863
    kinds: [cardinals, turns, side-corridors, names, ordinals]
  - id: off-12
    start: O-866
    instruction: "Turn left out of HR, pass the printer and take the first door on the right after it."
    plan: ool cf cf cf ior
    goal: O-871
    kinds: [landmarks, names, ordinals, side-corridors]
  - id: off-13
    start: O-873
    instruction: "go right out of 873, the room on your right by the window"
    plan: oor cf cf ior
    goal: R-122
    kinds: [landmarks, lowercase, names]
  - id: off-14
    start: O-877
    instruction: "Go lfet out of the directors office, walk up to the coner and turn rihgt, then the 4th dor on the lft."
    plan: ool cf cf cf cf cf rt cf cf cf cf iol
    goal: O-867
    kinds: [typos, turns, ordinals, high-ordinals, names, side-corridors]
  - id: off-15
    start: O-876
    instruction: "Out of 876 go left; next door on the right."
    plan: ool cf ior
    goal: O-874
    kinds: [next, simple, names]
  - id: off-16
    start: O-869
    instruction: "Go across the corridor from finance to the meeting room."
    plan: oio
    goal: R-121
    kinds: [across, names]
  - id: off-17
    start: O-878
    instruction: "Please exit to the right side, then in the big corridor turn on left and walk until the corner, after the corner is the first door of the left."
    plan: oor cf lt cf cf cf lt cf iol
    goal: O-872
    kinds: [non-native, turns, side-corridors, ordinals, polite]
  - id: off-18
    start: O-865
    instruction: "Hello there, would you be so kind as to deliver this parcel for me? When you leave my office, please turn right and walk along the corridor, past the side passage on your left and past the printer, until you get to the corner. Turn left there, go past the toilets and the boardroom, and it's the next door on your right after the boardroom. Thank you so much!"
    plan: oor cf cf cf cf cf lt cf cf cf cf ior
    goal: O-876
    kinds: [long, polite, turns, named-anchor, side-corridors, next, names]
  - id: off-19
    start: O-871
    instruction: "R, L at corner, 2nd L"
    plan: oor cf lt cf cf iol
    goal: B-84
    kinds: [terse, turns, ordinals]
  - id: off-20
    start: O-874
    instruction: "Turn right out of 874, round the corner, and it's on your left - not the first door, the second one."
    plan: oor cf cf cf rt cf cf iol
    goal: R-121
    kinds: [negation, turns, ordinals, names]
  - id: off-21
    start: O-879
    instruction: "take me to finance"
    plan: oor cf cf lt cf iol
    goal: O-869
    kinds: [goal-only, names, lowercase, turns, side-corridors]
  - id: off-22
    start: O-862
    instruction: "exit right and go in the 5th door on your left"
    plan: oor cf cf cf cf cf cf iol
    goal: O-870
    kinds: [ordinals, high-ordinals, side-corridors, lowercase]
  - id: off-23
    start: K-82
    instruction: "Out of the kitchen turn left. Take the first door on the right after HR."
    plan: ool cf cf ior
    goal: O-868
    kinds: [named-anchor, ordinals, names]
  - id: off-24
    start: O-878
    instruction: "Exit to the right, at the top of the corridor turn right and take the first door on your left."
    plan: oor cf rt iol
    goal: O-868
    kinds: [turns, ordinals, side-corridors]
