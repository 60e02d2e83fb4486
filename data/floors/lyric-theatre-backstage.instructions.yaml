map: lyric-theatre-backstage.map.yaml
instructions:
  - id: stg-01
    start: R-601
    instruction: Come out of dressing room 1 and turn left. Dressing room 3 is the next door on your left.
    plan: ool cf iol
    goal: R-603
    kinds: [names, next, simple]
  - id: stg-02
    start: R-605
    instruction: wig room to 703, straight across
    plan: oio
    goal: O-703
    kinds: [across, names, simple, terse, lowercase]
  - id: stg-03
    start: O-701
    instruction: Turn left out of the company manager's office and take the first left, into the crossover. The prompt office is the second door on your left, by the TV.
    plan: ool cf lt cf cf iol
    goal: O-720
    kinds: [names, ordinals, turns, side-corridors, landmarks]
  - id: stg-04
    start: O-703
    instruction: Exit 703 to the rigth, don't turn into the stage door corridor, go lfet at the corner and rehersal room 1 is the frist door on your right.
    plan: oor cf cf cf lt cf ior
    goal: R-607
    kinds: [typos, negation, names, ordinals, turns, side-corridors]
  - id: stg-05
    start: O-724
    instruction: green room?
    plan: oor cf cf rt cf iol
    goal: K-601
    kinds: [goal-only, names, lowercase, turns, side-corridors, terse]
  - id: stg-06
    start: R-602
    instruction: Come out of dressing room 2 and go right. Walk past three doors on your right and go into the fourth.
    plan: oor cf cf cf cf ior
    goal: O-703
    kinds: [cardinals, ordinals, high-ordinals, names, side-corridors]
  - id: stg-07
    start: R-609
    instruction: okay so from rehearsal room two you come out and go right, up to the corner, turn left, and then you're on the long corridor along the back, with the lighting office and the workshops and that, you don't go down the crossover in the middle, you just carry on all the way along to the far corner, turn left there and the band room's the first door on your right
    plan: oor cf lt cf cf cf cf cf cf cf cf lt cf ior
    goal: R-614
    kinds: [spoken, long, lowercase, negation, names, ordinals, turns, side-corridors]
  - id: stg-08
    start: O-719
    instruction: Out of 719 turn left, down to the end of the crossover, and go left, sorry, right. Dressing room 4 is the next door on your left after the wardrobe.
    plan: ool cf rt cf iol
    goal: R-604
    kinds: [correction, next, named-anchor, names, turns, side-corridors]
  - id: stg-09
    start: O-708
    instruction: Leave the lighting office to the left. It's the second door on your left after the sound room.
    plan: ool cf cf cf cf iol
    goal: O-712
    kinds: [named-anchor, ordinals, names, side-corridors]
  - id: stg-10
    start: R-613
    instruction: otu of the fly floor store go rihgt, left at teh corner, pass two doors on ur right and the costume stroe is the nxt one
    plan: oor cf lt cf cf cf ior
    goal: R-615
    kinds: [typos, lowercase, cardinals, next, names, turns]
  - id: stg-11
    start: O-715
    instruction: you go out from office 715 to the left side and walk to the corner, you turn left, you pass two doors of left side and company manager is the third one, where is sofa
    plan: ool cf cf cf lt cf cf cf iol
    goal: O-701
    kinds: [non-native, lowercase, cardinals, landmarks, ordinals, names, turns]
  - id: stg-12
    start: O-704
    instruction: so you come out of the stage manager's office, go left, and then straight away right, down the stage door corridor, and the fire officer's at the end on the right
    plan: ool rt cf cf ior
    goal: O-725
    kinds: [spoken, lowercase, names, dead-end, last, turns, side-corridors]
  - id: stg-13
    start: R-606
    instruction: Hello, I'm the new deputy stage manager, it's my first day, and I've been told to report to the musical director before the band call at two, but nobody has told me where the office is and this building is a maze of corridors going round and round. Could you please direct me to the musical director's office? Thank you so much.
    plan: ool cf cf cf cf cf cf cf rt cf cf iol
    goal: O-716
    kinds: [goal-only, polite, long, names, turns, side-corridors]
  - id: stg-14
    start: O-710
    instruction: Turn left out of office 710 and don't go down the crossover. The production manager's office is the next door on your right, facing it.
    plan: ool cf ior
    goal: O-711
    kinds: [next, negation, names, side-corridors]
  - id: stg-15
    start: O-709
    instruction: Out of 709 turn right and go into the first door on your right after the clock.
    plan: oor cf cf cf ior
    goal: O-711
    kinds: [landmarks, ordinals, names, side-corridors, simple]
  - id: stg-16
    start: B-604
    instruction: R out, sorry L out, L, 2nd R = wig rm
    plan: ool cf lt cf ior
    goal: R-605
    kinds: [terse, correction, names, ordinals, turns, side-corridors]
  - id: stg-17
    start: O-723
    instruction: Hello there, I've got a delivery of timber for the scenery workshop and the stage door keeper let me in. Would you mind telling me how to get there? I think you said to go right out of your office, left at the main corridor, and then right up the crossover behind the stage, past the tea room, and at the top turn right, and the workshop is the second door on the left. Cheers, much appreciated.
    plan: oor cf lt cf cf rt cf cf cf cf rt cf iol
    goal: R-611
    kinds: [polite, long, names, ordinals, turns, side-corridors]
  - id: stg-18
    start: O-714
    instruction: you go out of office 714 on left side and you enter in fifth door of left side
    plan: ool cf cf cf cf cf iol
    goal: O-709
    kinds: [non-native, lowercase, high-ordinals, ordinals, names, side-corridors]
  - id: stg-19
    start: K-603
    instruction: Come out of the tea room and go right, up to the top of the crossover, then turn right, sorry, I mean left, and it's the second door on the left.
    plan: oor cf lt cf cf iol
    goal: O-713
    kinds: [correction, names, ordinals, turns, side-corridors]
  - id: stg-20
    start: O-705
    instruction: right okay so you're in 705, you come out and turn left, up to the corner, and you turn left there onto the back corridor, and then you just walk along it and you walk past five doors on your left, that's the lighting office, the sound room, 710, then past the crossover, 712 and 713, and it's the sixth one, the last one before you get to the next corner
    plan: ool cf cf cf lt cf cf cf cf cf cf cf iol
    goal: K-602
    kinds: [spoken, long, lowercase, cardinals, high-ordinals, last, names, turns, side-corridors, ordinals]
  - id: stg-21
    start: O-721
    instruction: you go out of office 721 in the right direction, at the end you turn right, you go until the corner and turn right again, rehearsal room 2 is first door in left side
    plan: oor cf cf rt cf cf cf cf rt cf iol
    goal: R-609
    kinds: [non-native, lowercase, names, ordinals, turns, side-corridors]
  - id: stg-22
    start: B-601
    instruction: Turn right out of the toilets. Don't take the first turning on the left; take the next turning, on the right, and the stage door keeper is the first door on your left.
    plan: oor cf cf cf cf rt cf iol
    goal: O-723
    kinds: [negation, next, names, ordinals, turns, side-corridors]
  - id: stg-23
    start: R-614
    instruction: cosutme store pls
    plan: oor cf cf ior
    goal: R-615
    kinds: [goal-only, typos, lowercase, polite, names]
  - id: stg-24
    start: O-720
    instruction: erm so you're in the prompt office yeah, just pop straight across the corridor, it's the door right opposite
    plan: oio
    goal: O-721
    kinds: [across, spoken, lowercase, names]
