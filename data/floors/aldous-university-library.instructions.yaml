map: aldous-university-library.map.yaml
instructions:
  - id: stax-01
    start: O-701
    instruction: "Turn left out of the issue desk and walk past one door on your left; stack A is the one after it."
    plan: ool cf cf iol
    goal: R-702
    kinds: [simple, cardinals, names]
  - id: stax-02
    start: B-701
    instruction: "Hello, it's my first week as a research student and I've been told the manuscripts I need are kept in special collections, but this building is a maze and I've already walked round in a circle twice. Would you mind telling me how to get there from here? I'm just coming out of the toilets by the entrance, and my supervisor is meeting me there at ten."
    plan: oor cf cf cf cf cf cf lt cf cf cf lt cf cf cf cf cf cf rt cf cf cf rt cf cf cf cf cf iol
    goal: R-715
    kinds: [goal-only, polite, long, turns, side-corridors, names]
  - id: stax-03
    start: R-701
    instruction: "Leave short loan, go left and take the little corridor on the right, don't follow the main corridor round to the corner. Group study 3 is the second door on your left, at the dead end."
    plan: ool cf cf rt cf cf iol
    goal: O-708
    kinds: [side-corridors, turns, ordinals, negation, dead-end, names]
  - id: stax-04
    start: R-703
    instruction: "stack a is opposite stack b"
    plan: oio
    goal: R-702
    kinds: [across, names, simple, lowercase, terse]
  - id: stax-05
    start: O-710
    instruction: "Out of 710 turn right, then left at the corner. Walk past three doors on your left and seminar room 2 is the fourth one."
    plan: oor cf cf lt cf cf cf cf iol
    goal: O-715
    kinds: [cardinals, high-ordinals, ordinals, turns, names]
  - id: stax-06
    start: O-704
    instruction: "come out of subject librarians and go right, the print room is the next door on your right, by the printer"
    plan: oor cf ior
    goal: R-705
    kinds: [landmarks, next, names, lowercase, simple]
  - id: stax-07
    start: O-701
    instruction: "right so from the issue desk you head left, all the way along past the stacks and the print room to the end, it turns left, go up there past the staff room and it turns left again, then it's a long one, past the law library and the music library and the seminar rooms, right to the end, then you go right, past the head librarian, right again at the top, and rare books is the second on your left, just after the digitisation lab"
    plan: ool cf cf cf cf cf cf lt cf cf cf lt cf cf cf cf cf cf rt cf cf cf rt cf cf iol
    goal: R-714
    kinds: [long, spoken, turns, side-corridors, named-anchor, ordinals, names, lowercase]
  - id: stax-08
    start: R-706
    instruction: Out of the silent reading room turn right and go round the corner to the right. Then it's the first door on your right, sorry, on your left, the print room.
    plan: oor cf rt cf iol
    goal: R-705
    kinds: [correction, turns, ordinals, names]
  - id: stax-09
    start: R-707
    instruction: "go rigth, no wait left, out of the law libary and its the frist door on the right after acquistions"
    plan: ool cf cf ior
    goal: O-714
    kinds: [typos, correction, named-anchor, ordinals, names, lowercase]
  - id: stax-10
    start: O-716
    instruction: You exit the head librarian office by right hand, after you make left in the corner, periodicals is the first door on the right hand.
    plan: oor cf lt cf ior
    goal: R-710
    kinds: [non-native, turns, ordinals, names]
  - id: stax-11
    start: K-702
    instruction: "wheres the conservaton lab"
    plan: oor cf cf cf lt cf ior
    goal: R-712
    kinds: [goal-only, typos, turns, names, lowercase, terse]
  - id: stax-12
    start: O-711
    instruction: "Would you mind going right from cataloguing and left at the corner? The first door on your left is the law library; that's not it, you want the music library, the one after. Thanks!"
    plan: oor cf lt cf cf iol
    goal: R-708
    kinds: [polite, ordinals, negation, next, turns, names]
  - id: stax-13
    start: O-719
    instruction: "Turn right out of 719 and go to the dead end; special collections is the last door on the left, not the one on the right."
    plan: oor cf cf cf cf iol
    goal: R-715
    kinds: [dead-end, last, negation, names]
  - id: stax-14
    start: O-717
    instruction: "deputy's office: R out, R at corner, pass 3 on R, 4th R = 722"
    plan: oor cf cf rt cf cf cf cf ior
    goal: O-722
    kinds: [terse, cardinals, high-ordinals, ordinals, turns, names]
  - id: stax-15
    start: K-701
    instruction: "yeah so turn right out of the staff room, and it's, um, the door on your left by the lamp"
    plan: oor cf iol
    goal: O-710
    kinds: [spoken, landmarks, names, simple, lowercase]
  - id: stax-16
    start: O-703
    instruction: Come out of the enquiry desk, turn left and then immediately right down the study corridor. Group study 4 is the last door on your right.
    plan: ool rt cf cf ior
    goal: O-709
    kinds: [side-corridors, turns, last, dead-end, names]
  - id: stax-17
    start: R-713
    instruction: Could you kindly drop this box at the archivist's for me? Out of the digitisation lab to the right, left at the corner, and it's the first door on your left. Thanks ever so much.
    plan: oor cf lt cf iol
    goal: O-718
    kinds: [polite, turns, ordinals, names]
  - id: stax-18
    start: R-709
    instruction: "Leave the map room and turn left. Sorry, I always mix them up, I mean right, towards the law library end. At the end of that corridor go right, past the staff room, and right again at the bottom into the main corridor by the entrance. Walk past the print room and stack C, then take the little corridor on your left, and group study 2 is the first door on your right."
    plan: oor cf cf cf rt cf cf cf rt cf cf cf lt cf ior
    goal: O-707
    kinds: [long, correction, turns, side-corridors, ordinals, names]
  - id: stax-19
    start: O-721
    instruction: 722 is the door opposite seminar room 3.
    plan: oio
    goal: O-722
    kinds: [across, names, simple, lowercase]
  - id: stax-20
    start: R-710
    instruction: "erm the microfilm room, that's literally just across from periodicals, yeah"
    plan: oio
    goal: R-711
    kinds: [across, spoken, names, lowercase]
  - id: stax-21
    start: O-709
    instruction: "the cafe please"
    plan: ool cf cf rt cf cf cf lt cf cf cf lt cf cf cf cf cf cf rt cf cf cf rt cf cf cf iol
    goal: K-702
    kinds: [goal-only, polite, turns, side-corridors, names, terse, lowercase]
  - id: stax-22
    start: O-716
    instruction: From the head librarian's office turn right and left at the corner; then it's the fifth door on your left, the last one before the next corner.
    plan: oor cf lt cf cf cf cf cf iol
    goal: O-712
    kinds: [high-ordinals, ordinals, last, turns, names]
  - id: stax-23
    start: O-720
    instruction: "From reading room 2 you go on the right; seminar room 3 it is next door of left after the cafe."
    plan: oor cf cf iol
    goal: O-721
    kinds: [non-native, named-anchor, next, names]
  - id: stax-24
    start: R-714
    instruction: "rare books -> L out, loo is the door by the chiar on ur R"
    plan: ool cf ior
    goal: B-703
    kinds: [typos, terse, landmarks, names]
