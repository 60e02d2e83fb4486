map: kestrel-hotel-basement.map.yaml
instructions:
  - id: bsmt-01
    start: O-902
    instruction: "time office -> R out, 3rd L = canteen"
    plan: oor cf cf cf iol
    goal: K-901
    kinds: [terse, ordinals, names]
  - id: bsmt-02
    start: O-901
    instruction: "Hi, I'm the new night porter and I've got a bag of towels for the laundry. Could you tell me how to get there from security, please?"
    plan: ool cf cf cf cf cf rt cf iol
    goal: R-905
    kinds: [goal-only, polite, turns, names]
  - id: bsmt-03
    start: R-901
    instruction: "so er come out of the locker room and turn left, follow the corridor round the corner to the right, and the linen store is, um, the second door on your left"
    plan: ool cf cf cf cf rt cf cf iol
    goal: R-906
    kinds: [spoken, turns, ordinals, names, lowercase]
  - id: bsmt-04
    start: K-901
    instruction: The uniform room is right across the corridor from the canteen, just go straight over.
    plan: oio
    goal: R-903
    kinds: [across, names, simple]
  - id: bsmt-05
    start: O-907
    instruction: "Leave the chief engineer's office and turn right. Walk past the little corridor on your left and take the next door on your left, the pastry kitchen, by the fridge."
    plan: oor cf cf cf iol
    goal: K-902
    kinds: [side-corridors, next, landmarks, names]
  - id: bsmt-06
    start: R-904
    instruction: "Out of the training room go right and round the corner. At the bottom turn left at the next corner, then pass four doors on your right and go in the fifth one."
    plan: oor cf rt cf cf cf cf lt cf cf cf cf cf ior
    goal: K-903
    kinds: [cardinals, high-ordinals, ordinals, turns, side-corridors, names]
  - id: bsmt-07
    start: O-911
    instruction: "Turn right out of receiving and walk to the dead end; goods inward is the door on your left there, not the one on your right."
    plan: oor cf cf iol
    goal: O-912
    kinds: [dead-end, negation, names]
  - id: bsmt-08
    start: R-912
    instruction: "leave the cold store and turn left, sorry, right i mean, go up to the corner and turn left, and the dry store is the first door on your right"
    plan: oor cf lt cf ior
    goal: R-910
    kinds: [correction, turns, ordinals, names, lowercase]
  - id: bsmt-09
    start: O-903
    instruction: "from HR turn rigth, go round the cornr and its the 2nd door on the left after the laundy"
    plan: oor cf cf cf rt cf cf cf iol
    goal: O-906
    kinds: [named-anchor, typos, turns, ordinals, names]
  - id: bsmt-10
    start: O-909
    instruction: "ok so you're in the head chef's office, right, come out and turn left, um, and it's only a step, there's a little corridor going off on your right, opposite the print room, take that one, and payroll is the first door on your right, if you get to the toilet at the end you've gone a bit too far, ok"
    plan: ool cf rt cf ior
    goal: O-915
    kinds: [spoken, side-corridors, turns, ordinals, names, lowercase, long]
  - id: bsmt-11
    start: R-913
    instruction: "wheres the staff canteen from here"
    plan: oor cf cf lt cf cf cf cf cf cf rt cf cf cf cf lt cf cf ior
    goal: K-901
    kinds: [goal-only, turns, side-corridors, names, lowercase, typos]
  - id: bsmt-12
    start: O-905
    instruction: "Out of housekeeping you turn right. Is not first door of left, is the door after."
    plan: oor cf cf iol
    goal: O-906
    kinds: [non-native, negation, ordinals, names]
  - id: bsmt-13
    start: R-905
    instruction: "Come out of the laundry and go right, wait, no, left; the sewing room is the door by the table on your right."
    plan: ool cf cf ior
    goal: R-907
    kinds: [landmarks, correction, names]
  - id: bsmt-14
    start: R-908
    instruction: "exit boiler room, turn left, first door on the left after the fridge"
    plan: ool cf cf cf cf iol
    goal: R-910
    kinds: [landmarks, side-corridors, ordinals, names, lowercase, terse]
  - id: bsmt-15
    start: O-913
    instruction: "You go out from the office 913 and you turn to left, you walk until the corner and you turn to left also, then it is the second door of right side."
    plan: ool cf cf cf cf lt cf cf ior
    goal: K-902
    kinds: [non-native, turns, ordinals, names]
  - id: bsmt-16
    start: O-901
    instruction: "Go out of security and turn left. Pass three doors on your left; the duty manager is the fourth, the last one before the corner."
    plan: ool cf cf cf cf iol
    goal: O-904
    kinds: [cardinals, high-ordinals, ordinals, last, names]
  - id: bsmt-17
    start: O-914
    instruction: Would you be kind enough to take these invoices over to payroll? It's the door just opposite accounts. Thank you so much.
    plan: oio
    goal: O-915
    kinds: [polite, across, names, simple]
  - id: bsmt-18
    start: O-916
    instruction: "916 -> R out, to the end of the stub, L, print room straight away on your R"
    plan: oor cf cf lt ior
    goal: R-911
    kinds: [terse, side-corridors, turns, names]
  - id: bsmt-19
    start: O-912
    instruction: "ok from goods in you want to trun right and go all the way up to the corner, turn left there and keep going past the print room and teh boiler room right to the end were it bends, go right, up past the laundry to the next bend, turn left and the womens lockers are the door on your left just after HR, second last before the end"
    plan: oor cf cf cf cf lt cf cf cf cf cf cf rt cf cf cf cf lt cf cf cf cf iol
    goal: R-902
    kinds: [long, ordinals, typos, turns, side-corridors, named-anchor, last, names]
  - id: bsmt-20
    start: K-903
    instruction: cold store pls
    plan: oor cf rt cf iol
    goal: R-912
    kinds: [goal-only, terse, polite, turns, names, lowercase]
  - id: bsmt-21
    start: R-906
    instruction: "Could you please come out of the linen store, go left and round the corner? Pass two doors on your left, and the next door on the left is the pastry kitchen."
    plan: ool cf cf lt cf cf cf cf iol
    goal: K-902
    kinds: [polite, cardinals, next, side-corridors, turns, names]
  - id: bsmt-22
    start: R-914
    instruction: "right yeah so come out the waste room, turn right and just go to the very end, it's the one on your right"
    plan: oor cf ior
    goal: O-913
    kinds: [spoken, dead-end, last, names, lowercase]
  - id: bsmt-23
    start: R-903
    instruction: "Leave the uniform room and turn left, no, right, sorry. Follow the corridor round to the right, all the way down to the next corner and turn left there. The dry store is the fourth door on your left, the corridor opening doesn't count as a door. It's directly opposite the butchery, and if you reach the next corner you've gone too far."
    plan: oor cf cf rt cf cf cf cf lt cf cf cf cf cf iol
    goal: R-910
    kinds: [long, correction, high-ordinals, ordinals, turns, side-corridors, names]
  - id: bsmt-24
    start: B-901
    instruction: "hr is straight across from the loos"
    plan: oio
    goal: O-903
    kinds: [across, names, lowercase, simple, terse]
