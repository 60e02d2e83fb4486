map: wavelength-radio-house.map.yaml
instructions:
  - id: radio-01
    start: O-801
    instruction: "reception: L out, straight over the newsroom, 1st L (812)"
    plan: ool cf cf cf cf chs cf iol
    goal: O-812
    kinds: [terse, names, ordinals, halls]
  - id: radio-02
    start: R-702
    instruction: Studio 2 is straight across the corridor from studio 1.
    plan: oio
    goal: R-703
    kinds: [across, simple, names]
  - id: radio-03
    start: O-804
    instruction: you go from news editor office to the office in front, across corridor
    plan: oio
    goal: O-805
    kinds: [across, non-native, lowercase, names, simple]
  - id: radio-04
    start: O-818
    instruction: finace to HR, its rigth oposite
    plan: oio
    goal: O-819
    kinds: [across, typos, names, terse]
  - id: radio-05
    start: R-709
    instruction: Could you take me to the office opposite master control, please?
    plan: oio
    goal: O-814
    kinds: [across, polite, names]
  - id: radio-06
    start: R-713
    instruction: From the engineering workshop go into 823, no, sorry, 822, the one straight across.
    plan: oio
    goal: O-822
    kinds: [across, correction, names]
  - id: radio-07
    start: O-817
    instruction: boardroom please
    plan: oio
    goal: R-711
    kinds: [across, goal-only, polite, names, lowercase]
  - id: radio-08
    start: O-802
    instruction: Out of security turn right and go straight through the newsroom, don't turn, then pass three doors on your right and go into the fourth.
    plan: oor cf cf cf chs cf cf cf cf ior
    goal: O-816
    kinds: [cardinals, negation, high-ordinals, ordinals, halls, names]
  - id: radio-09
    start: O-807
    instruction: Go left out of the sports desk and right at the corner. The music library is the first door on the left after the travel desk, the one by the bookshelf.
    plan: ool cf rt cf cf cf iol
    goal: R-707
    kinds: [names, named-anchor, ordinals, turns, landmarks]
  - id: radio-10
    start: R-708
    instruction: so from the record archive you come out and it's left, obviously, cos it's the end, walk down past the music library and round the corner to the left, then along past the edit suite and the studio and the news editor and you come out in the newsroom, you go straight over it, right across to the other side, and the podcast studio is the third door on the right, by the printer
    plan: ool cf cf cf cf lt cf cf cf cf chs cf cf cf ior
    goal: R-715
    kinds: [spoken, long, lowercase, names, ordinals, turns, halls, landmarks]
  - id: radio-11
    start: K-701
    instruction: From the cafe go right into the newsroom and turn right, no, left, sorry. Studio 3 is the second door on your left.
    plan: oor cf chl cf cf iol
    goal: R-704
    kinds: [correction, names, ordinals, halls]
  - id: radio-12
    start: O-812
    instruction: Leave 812 to the left. The next door on your left after master control is the programme controller.
    plan: ool cf cf iol
    goal: O-815
    kinds: [named-anchor, next, names, simple]
  - id: radio-13
    start: O-813
    instruction: you exit weather centre by the right, studio 4 is first door of right side after office 814
    plan: oor cf cf ior
    goal: R-710
    kinds: [non-native, named-anchor, lowercase, names, ordinals]
  - id: radio-14
    start: R-701
    instruction: Out of the waiting room go right. At the newsroom don't go straight on or left, turn right, and IT is the first door on your left after the engineering workshop.
    plan: oor cf cf cf cf chr cf cf iol
    goal: O-823
    kinds: [negation, named-anchor, names, ordinals, halls]
  - id: radio-15
    start: O-804
    instruction: wether centre??
    plan: oor cf chl cf ior
    goal: O-813
    kinds: [goal-only, typos, lowercase, names, halls]
  - id: radio-16
    start: O-825
    instruction: Would you take me to the managing director, please?
    plan: oor cf cf cf cf chr cf cf cf cf cf rt cf cf cf cf ior
    goal: O-821
    kinds: [goal-only, polite, names, halls, turns]
  - id: radio-17
    start: O-805
    instruction: 805 - R out, R at corner, 4th on R
    plan: oor cf cf cf rt cf cf cf cf ior
    goal: R-708
    kinds: [terse, ordinals, high-ordinals, turns, names]
  - id: radio-18
    start: O-815
    instruction: you go out of the programme controller office on the left side, at the corner you turn to right, you pass three door of left side and green room is the fourth, at the end of corridor
    plan: ool cf cf rt cf cf cf cf iol
    goal: R-712
    kinds: [non-native, lowercase, cardinals, ordinals, high-ordinals, dead-end, last, names, turns]
  - id: radio-19
    start: O-816
    instruction: you go out of 816 on right side, again right at the corner, you enter in first door of right side after the vase, it is last one at the end
    plan: oor cf rt cf cf cf cf ior
    goal: O-821
    kinds: [non-native, lowercase, landmarks, dead-end, last, ordinals, turns, names]
  - id: radio-20
    start: R-712
    instruction: Hi, I'm one of today's guests and I'm sitting in the green room, but the producer says I'm on air in studio 1 in five minutes. Could you tell me how to get there, please? I think I go right out of here, along to the corner and left, then all the way down past the kitchen and master control into the newsroom, straight across it, and then I pass one door on my right and studio 1 is the next one on the right. Thanks!
    plan: oor cf cf cf cf lt cf cf cf cf cf chs cf cf ior
    goal: R-702
    kinds: [long, polite, cardinals, next, names, halls, turns]
  - id: radio-21
    start: O-819
    instruction: um right so from HR you come out and go left, down to the corner and round to the right, no wait, to the left, yeah left, and the staff kitchen's the first door on your right
    plan: ool cf cf lt cf ior
    goal: K-702
    kinds: [spoken, correction, names, ordinals, turns]
  - id: radio-22
    start: O-822
    instruction: "822 -> R, to the end, R side: not chief engineer, the toilet"
    plan: oor cf cf cf ior
    goal: B-704
    kinds: [terse, negation, dead-end, last, names]
  - id: radio-23
    start: O-809
    instruction: out of the travle desk turn rihgt and go in the nxt door on the left
    plan: oor cf iol
    goal: O-808
    kinds: [next, typos, lowercase, names]
  - id: radio-24
    start: B-701
    instruction: ok yeah from the loo just go left and it's the second door on your right, the cafe
    plan: ool cf cf ior
    goal: K-701
    kinds: [spoken, lowercase, names, ordinals, simple]
