map: saltmarsh-ferry-terminal.map.yaml
instructions:
  - id: ferry-01
    start: R-601
    instruction: "From the ticket office turn left and go past two doors on your left; check-in is the next one."
    plan: ool cf cf cf iol
    goal: R-602
    kinds: [simple, cardinals, next, names]
  - id: ferry-02
    start: O-602
    instruction: "turn left out of info, at the end turn right, and the first door on your left is duty free"
    plan: ool cf cf cf rt iol
    goal: O-611
    kinds: [turns, side-corridors, ordinals, names, lowercase]
  - id: ferry-03
    start: O-601
    instruction: gate 4?
    plan: oor cf cf cf cf rt cf cf cf cf chl cf cf cf iol
    goal: R-611
    kinds: [goal-only, turns, halls, side-corridors, names, terse, lowercase]
  - id: ferry-04
    start: K-601
    instruction: "Go right out of the cafe and left at the end. At the hall take the pier on the right; gate 1 is the third door on your left, the last one, at the dead end."
    plan: oor cf cf lt cf cf cf cf chr cf cf cf iol
    goal: R-607
    kinds: [halls, turns, side-corridors, ordinals, last, dead-end, names]
  - id: ferry-05
    start: O-605
    instruction: "Family room is in the front of newsagent, you go across."
    plan: oio
    goal: R-603
    kinds: [non-native, across, names, simple]
  - id: ferry-06
    start: O-603
    instruction: "Hi, could you help me please? Exit lost property to the left and turn right at the top. Pass three doors on your left and go into the fourth."
    plan: ool cf cf rt cf cf cf iol
    goal: R-604
    kinds: [polite, cardinals, high-ordinals, ordinals, turns, side-corridors, names]
  - id: ferry-07
    start: O-608
    instruction: "Turn left out of 608, sorry, I mean right, and walk along to the chemist; it's the door by the sofa on your left."
    plan: oor cf cf cf iol
    goal: O-612
    kinds: [landmarks, side-corridors, correction, names]
  - id: ferry-08
    start: R-610
    instruction: "ok so you're at gate 3, right, and you've missed the boat, don't worry, come out and go right, back into the big hall, then right again along the concourse, past the bag shop and the chemist and passport control, and opposite duty free there's the corridor on the left that goes back out to the front, go down there and check-in is the first door on your right"
    plan: oor cf chr cf cf cf cf lt cf ior
    goal: R-602
    kinds: [long, spoken, halls, turns, side-corridors, ordinals, names, lowercase]
  - id: ferry-09
    start: O-621
    instruction: Out of marine engineers go right, no, left, down towards the end, and the port manager is the next door on your left.
    plan: ool cf iol
    goal: O-622
    kinds: [correction, next, names]
  - id: ferry-10
    start: O-613
    instruction: "lef out of the bag shop, sandwhich bar is the 2nd door on ur left after customs, the corridor dosnt count"
    plan: ool cf cf cf cf iol
    goal: K-602
    kinds: [typos, named-anchor, side-corridors, ordinals, names, lowercase]
  - id: ferry-11
    start: O-615
    instruction: You go out of harbour master to the right side, in the hall you go to left, then passport control it is the fifth door on left side, after duty free.
    plan: oor cf chl cf cf cf cf cf iol
    goal: O-609
    kinds: [non-native, halls, high-ordinals, ordinals, side-corridors, named-anchor, names]
  - id: ferry-12
    start: R-608
    instruction: "Left out of the crew room, down to the dead end, and port police is on the right, not the freight office on the left."
    plan: ool cf cf ior
    goal: O-619
    kinds: [dead-end, last, negation, names]
  - id: ferry-13
    start: B-603
    instruction: Excuse me, could you tell me where the lorry drivers' lounge is?
    plan: oio
    goal: R-609
    kinds: [goal-only, polite, across, names]
  - id: ferry-14
    start: K-603
    instruction: "bar -> L out, straight over hall, all the way to the end, last R = 624"
    plan: ool cf chs cf cf cf ior
    goal: O-624
    kinds: [terse, halls, last, dead-end, names]
  - id: ferry-15
    start: O-604
    instruction: "Right out of the security office and right at the top. Not the first door on your right, the next one, by the sofa."
    plan: oor cf rt cf cf ior
    goal: O-613
    kinds: [negation, ordinals, next, turns, side-corridors, landmarks, names]
  - id: ferry-16
    start: O-614
    instruction: "Out of 614 turn left and walk past five doors on your right. The newsagent is the sixth, the very last one before the hall."
    plan: ool cf cf cf cf cf cf ior
    goal: O-605
    kinds: [cardinals, high-ordinals, ordinals, last, side-corridors, names]
  - id: ferry-17
    start: R-607
    instruction: "hi its dave from the linesmen, ive left my jacket in operations. from gate 1 come out and go rigth, down the pier into the hall and turn left along the main concourse, keep going the whole lenght of it past duty free and the chemist till you get to the other hall, then left again, no hang on, yeah left, up the pier towards gate 4, operations is the 2nd door on your right, the one after the bar"
    plan: oor cf cf cf chl cf cf cf cf cf cf cf cf chl cf cf ior
    goal: O-620
    kinds: [long, typos, correction, halls, side-corridors, ordinals, named-anchor, names, lowercase]
  - id: ferry-18
    start: B-602
    instruction: "left out of baby change, straight across the hall into the other pier, don't turn onto the concourse, drivers lounge is the second door on the left"
    plan: ool cf chs cf cf iol
    goal: R-609
    kinds: [halls, ordinals, negation, names, lowercase]
  - id: ferry-19
    start: R-605
    instruction: "so the chapel, yeah, gate 2's the door right across from it"
    plan: oio
    goal: R-606
    kinds: [across, spoken, names, lowercase]
  - id: ferry-20
    start: O-623
    instruction: lost proprety
    plan: oor cf cf cf chl cf cf cf cf lt cf cf ior
    goal: O-603
    kinds: [goal-only, typos, turns, halls, side-corridors, names, terse, lowercase]
  - id: ferry-21
    start: R-613
    instruction: "you turn left when you go out of first aid, the gate 5 is near of the tv on right side"
    plan: ool cf ior
    goal: R-612
    kinds: [non-native, landmarks, names, lowercase, simple]
  - id: ferry-22
    start: O-601
    instruction: "Would you be able to point me to the bureau de change, please? Okay: right out of left luggage, all the way up, left at the end, and it's the third door on the right, counting duty free. Lovely, thank you."
    plan: oor cf cf cf cf lt cf cf ior
    goal: O-606
    kinds: [polite, turns, side-corridors, ordinals, names]
  - id: ferry-23
    start: O-624
    instruction: "um so out of 624 you go left and the toilet, the one by the lockers, that's on your left"
    plan: ool cf iol
    goal: B-604
    kinds: [landmarks, spoken, names, lowercase, simple]
  - id: ferry-24
    start: O-619
    instruction: "My friend, from the port police you must exit to the left side and go straight until the hall, in the hall you take the right direction and you walk all the concourse until the end, there is another hall, you take left, and the bar it is the first door of the right side, in front of gate 3. You cannot miss it."
    plan: ool cf cf cf chr cf cf cf cf cf cf cf cf chl cf ior
    goal: K-603
    kinds: [long, non-native, halls, side-corridors, ordinals, names]
