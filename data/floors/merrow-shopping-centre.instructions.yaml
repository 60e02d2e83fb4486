map: merrow-shopping-centre.map.yaml
instructions:
  - id: mall-01
    start: O-203
    instruction: "Come out of the phone shop and turn right, no, left. Go through the court and carry straight on; the bookshop is the second shop on your left, with the books outside."
    plan: ool cf cf cf chs cf cf iol
    goal: O-209
    kinds: [halls, ordinals, correction, landmarks, names]
  - id: mall-02
    start: O-202
    instruction: "mum wheres screen 2"
    plan: oor cf cf cf cf chl cf cf cf iol
    goal: R-207
    kinds: [goal-only, halls, names, lowercase, terse]
  - id: mall-03
    start: R-203
    instruction: "out of the opticians turn left, at the central court take the way on the right and customer services is the first door on your left"
    plan: ool cf cf chr cf iol
    goal: R-209
    kinds: [halls, ordinals, names, lowercase]
  - id: mall-04
    start: O-207
    instruction: Unit 10 is just across from the shoe shop.
    plan: oio
    goal: O-208
    kinds: [across, names, simple]
  - id: mall-05
    start: O-211
    instruction: "Leave unit 14 turning left, not right, and go into the shop by the shoes on your right."
    plan: ool cf cf ior
    goal: O-207
    kinds: [landmarks, negation, names]
  - id: mall-06
    start: K-204
    instruction: "right so you come out of the coffee shop and you go left, up to the end court thing, and you turn left into the main mall, then you just keep walking straight, through the big middle court where the customer services sign is, keep going, past the toy shop and the bookshop, through the next court as well, and the bank's the very first one on your right after that, just before the pharmacy"
    plan: ool cf cf chl cf cf cf cf chs cf cf cf cf cf chs cf ior
    goal: R-202
    kinds: [long, spoken, halls, ordinals, names, lowercase]
  - id: mall-07
    start: O-201
    instruction: "exit unit 1 go left, straigth thru the court, walk passed 3 shops on ur left and the toy shop is the nxt one"
    plan: ool cf cf cf cf chs cf cf cf cf iol
    goal: O-212
    kinds: [typos, cardinals, next, halls, names, lowercase]
  - id: mall-08
    start: O-204
    instruction: "Leave unit 4 to the right and cross the West Court straight, then the Central Court straight as well. Pass one door on the left, and the department store is the next one."
    plan: oor cf cf cf chs cf cf cf cf cf chs cf cf iol
    goal: R-208
    kinds: [halls, cardinals, next, names]
  - id: mall-09
    start: O-205
    instruction: You exit from unit 6 to right side, you cross the court, the toy shop is fourth door in left side.
    plan: oor cf cf chs cf cf cf cf iol
    goal: O-212
    kinds: [non-native, high-ordinals, ordinals, halls, names]
  - id: mall-10
    start: R-209
    instruction: Out of customer services turn left and go to the end. The baby change is on the left there, not security opposite it.
    plan: ool cf cf iol
    goal: B-202
    kinds: [dead-end, negation, last, names]
  - id: mall-11
    start: O-216
    instruction: "From the jeweller go left... sorry, right, into the court at the end and turn right. Noodle bar is the first on your left."
    plan: oor cf cf cf chr cf iol
    goal: K-202
    kinds: [correction, halls, ordinals, names]
  - id: mall-12
    start: O-220
    instruction: Excuse me, would you mind showing me the way to the ice cream parlour? My daughter has been asking all morning.
    plan: ool cf chl cf cf cf cf cf chr cf cf cf ior
    goal: K-201
    kinds: [goal-only, polite, halls, names]
  - id: mall-13
    start: R-206
    instruction: "bowling -> L out, L at court, 3rd L"
    plan: ool cf cf chl cf cf cf iol
    goal: R-203
    kinds: [terse, halls, ordinals, names]
  - id: mall-14
    start: O-218
    instruction: Out of the electronics shop turn right and go through the middle court. It's the next door on your right after the toy shop.
    plan: oor cf cf cf chs cf cf ior
    goal: R-203
    kinds: [named-anchor, next, halls, names]
  - id: mall-15
    start: R-208
    instruction: "you come out from department store and turn to right, the shop under the clock is in your left"
    plan: oor cf iol
    goal: O-216
    kinds: [non-native, landmarks, names, simple, lowercase]
  - id: mall-16
    start: B-201
    instruction: "From the toilets go right, into the court and turn right. Unit 25 is the last shop on the right; don't go on into the end court."
    plan: oor cf cf chr cf cf cf ior
    goal: O-219
    kinds: [last, negation, halls, names]
  - id: mall-17
    start: K-202
    instruction: "Leave the noodle bar and turn right, then at the top turn right, sorry, left I mean, into the mall. Walk all the way back through the Central Court without turning off. Then count the shops on your left: unit 10 is the fourth one, directly opposite the shoe shop. If you come out into the West Court you have gone too far."
    plan: oor cf chl cf cf cf cf chs cf cf cf cf iol
    goal: O-208
    kinds: [long, correction, high-ordinals, ordinals, halls, names]
  - id: mall-18
    start: O-212
    instruction: Pop across to unit 16 from the toy shop, it's the door directly opposite.
    plan: oio
    goal: O-213
    kinds: [across, names, simple]
  - id: mall-19
    start: R-205
    instruction: Please you go out of screen 1 to the right, after in the court you go left and you walk all the straight until next court, there you take right, first aid is in second door of right hand.
    plan: oor cf cf chl cf cf cf cf cf chr cf cf ior
    goal: R-210
    kinds: [non-native, halls, ordinals, names]
  - id: mall-20
    start: B-203
    instruction: burgr bar??
    plan: ool cf cf iol
    goal: K-203
    kinds: [goal-only, typos, names, terse, lowercase]
  - id: mall-21
    start: O-219
    instruction: "erm so come out of 25 and go left, and just keep going, through the middle court, and then you pass, what, three shops on your right, and the shoe shop's the one after"
    plan: ool cf cf cf chs cf cf cf cf ior
    goal: O-207
    kinds: [spoken, cardinals, halls, names, lowercase]
  - id: mall-22
    start: R-204
    instruction: "You turn right from box office and again right in the court. Pharmacy is at right hand, not the bank but the door after."
    plan: oor cf chr cf cf ior
    goal: R-201
    kinds: [non-native, negation, halls, names]
  - id: mall-23
    start: O-222
    instruction: "hiya delivery for unit 12 but the app is no use in here. ok so out of unit 30 you go rigth, up past the play area and the burgr bar to the court, left in to the main mall, all the way along past the department store thru the big court in the midle, keep straigt, then its on your left, the first door after unit 14, oposite the bookshop"
    plan: oor cf cf cf chl cf cf cf cf chs cf cf cf iol
    goal: O-210
    kinds: [long, ordinals, typos, named-anchor, halls, names, lowercase]
  - id: mall-24
    start: O-220
    instruction: "yeah so turn right out of centre management and go right to the end, security's on the right there, ok"
    plan: oor cf cf ior
    goal: O-221
    kinds: [dead-end, last, spoken, names, simple, lowercase]
