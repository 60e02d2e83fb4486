map: parkway-superstore.map.yaml
instructions:
  - id: mart-01
    start: O-601
    instruction: the dock?
    plan: ool cf cf cf cf cf cf cf cf cf cf chr cf cf cf ior
    goal: R-515
    kinds: [goal-only, names, halls, side-corridors, lowercase]
  - id: mart-02
    start: R-503
    instruction: Leave the staff room, turn right and enter the first door on your right after the clock.
    plan: oor cf cf cf ior
    goal: B-501
    kinds: [simple, landmarks, ordinals, names, side-corridors]
  - id: mart-03
    start: O-603
    instruction: Cross over from 603 to 604.
    plan: oio
    goal: O-604
    kinds: [across, simple, names]
  - id: mart-04
    start: O-602
    instruction: Turn right out of office 602, take the next corridor on your left, and the bakery is the first door on your left.
    plan: oor cf lt cf iol
    goal: R-506
    kinds: [next, names, turns, side-corridors, ordinals]
  - id: mart-05
    start: R-504
    instruction: Could you take this to the first door on the left after the canteen, please? Go right out of the print room.
    plan: oor cf cf cf iol
    goal: R-505
    kinds: [polite, named-anchor, ordinals, names, side-corridors]
  - id: mart-06
    start: R-505
    instruction: security office?
    plan: ool cf chl cf iol
    goal: O-620
    kinds: [goal-only, names, halls, lowercase]
  - id: mart-07
    start: O-612
    instruction: L out, sorry, R out, R at the bottom, 1st R, last door L
    plan: oor cf rt cf cf cf rt cf cf cf iol
    goal: O-611
    kinds: [terse, correction, ordinals, turns, side-corridors, last, dead-end]
  - id: mart-08
    start: O-605
    instruction: Trun right out of offcie 605 and go into the forth door on your rigth.
    plan: oor cf cf cf cf cf ior
    goal: O-608
    kinds: [high-ordinals, typos, ordinals, names, side-corridors]
  - id: mart-09
    start: O-617
    instruction: You go out of goods-in office to right side, you arrive in the loading bay and you turn on your left. You pass one door on right hand, and after the cold corridor you enter the next door of right hand, it is canteen.
    plan: oor cf chl cf cf cf ior
    goal: K-501
    kinds: [non-native, cardinals, next, names, halls, side-corridors]
  - id: mart-10
    start: K-501
    instruction: Turn right out of the canteen; the first door on your left after the printer.
    plan: oor cf cf cf iol
    goal: O-605
    kinds: [landmarks, ordinals, names, side-corridors]
  - id: mart-11
    start: R-501
    instruction: Come out of customer services to the right and walk past four doors on your left; the fifth is the canteen.
    plan: oor cf cf cf cf cf cf cf iol
    goal: K-501
    kinds: [cardinals, high-ordinals, ordinals, names, side-corridors]
  - id: mart-12
    start: O-609
    instruction: ok, so from 609 in the bakery corridor, you come out and go left, down to the main corridor, and go left there, so you're heading towards the loading bay end, and you go past the staff room and then there's another corridor on your left, that's the staff one, go up there, all the way up past the lockers, right to the end, and first aid's the fourth door on the right, the very last one, it's got a green sign
    plan: ool cf lt cf cf cf lt cf cf cf cf ior
    goal: R-510
    kinds: [spoken, long, lowercase, names, turns, side-corridors, last, dead-end, high-ordinals, ordinals]
  - id: mart-13
    start: O-610
    instruction: tunr rihgt out of 610, not lfet, and its the lsat door on yuor rigth
    plan: oor cf ior
    goal: R-508
    kinds: [typos, lowercase, negation, last, names]
  - id: mart-14
    start: O-606
    instruction: Turn left out of 606, no sorry, right, and take the first corridor on your right; HR is the first door on your left after the lockers.
    plan: oor cf rt cf cf cf iol
    goal: O-614
    kinds: [correction, landmarks, names, turns, side-corridors, ordinals]
  - id: mart-15
    start: R-509
    instruction: so you come out of the locker room and go right, and it's not the first door on the right, it's the one after, right at the end
    plan: oor cf cf ior
    goal: R-510
    kinds: [spoken, negation, lowercase, last, dead-end, names, ordinals]
  - id: mart-16
    start: R-513
    instruction: where is HR please
    plan: ool cf cf rt cf cf cf rt cf cf cf iol
    goal: O-614
    kinds: [goal-only, polite, names, turns, side-corridors]
  - id: mart-17
    start: R-514
    instruction: You leave from returns on the left side, you cross the loading bay straight, and it is the next door on your right.
    plan: ool cf chs cf ior
    goal: O-621
    kinds: [non-native, next, halls, names]
  - id: mart-18
    start: O-620
    instruction: Come out of security, turn right, go straight across the bay, walk past two doors on your right and go into the third, the dock at the end.
    plan: oor cf chs cf cf cf ior
    goal: R-515
    kinds: [cardinals, halls, names, dead-end, ordinals]
  - id: mart-19
    start: R-512
    instruction: Would you go across from the freezer into the chiller, please?
    plan: oio
    goal: R-511
    kinds: [across, polite, names, simple]
  - id: mart-20
    start: O-618
    instruction: 618 -> toilets oppsite
    plan: oio
    goal: B-504
    kinds: [across, terse, typos, names, lowercase]
  - id: mart-21
    start: O-616
    instruction: You are going out from 616 on right side, at the end you turn to right side and you walk until the staff corridor, you turn right side. The toilets of staff is the door after the manager office on left.
    plan: oor cf cf rt cf cf cf rt cf cf iol
    goal: B-503
    kinds: [non-native, named-anchor, names, turns, side-corridors]
  - id: mart-22
    start: R-502
    instruction: Good afternoon! When you have a moment, could you please bring this parcel from the pharmacy stockroom to the drivers' rest room? Turn right as you come out, not left, then follow the service corridor all the way along, past the staff corridor and the canteen, into the loading bay at the end. Turn left there, and the rest room is the second door on the left, at the far end. Thank you so much.
    plan: oor cf cf cf cf cf cf cf cf chl cf cf iol
    goal: O-622
    kinds: [polite, long, negation, names, halls, side-corridors, ordinals, dead-end]
  - id: mart-23
    start: O-619
    instruction: yeah hi, so from 619 you go right, up to the loading bay, and then you go right, no, hang on, left, along the long corridor, all the way back, past the canteen, past the staff room, and the bakery corridor's the last one on your right, go up there, and the flour store's the second door on the left, the one just after the bakery
    plan: oor cf cf cf chl cf cf cf cf cf cf cf cf rt cf cf iol
    goal: R-507
    kinds: [spoken, correction, long, lowercase, names, halls, turns, side-corridors, ordinals, named-anchor]
  - id: mart-24
    start: O-621
    instruction: 621 r out, last on the left
    plan: oor cf iol
    goal: O-622
    kinds: [terse, lowercase, last, names]
