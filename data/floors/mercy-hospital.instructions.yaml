map: mercy-hospital.map.yaml
notes:
  - "Held out (README.md): written blind, gold plans by hand before any model saw them."
instructions:
  - id: hos-01
    start: R-101
    instruction: "Leave the waiting room turning left, cross the lobby straight ahead and enter the first door on the right."
    plan: ool cf cf chs cf ior
    goal: O-837
    kinds: [halls, ordinals, names]
  - id: hos-02
    start: O-832
    instruction: "Would you mind taking me to the pharmacy, please?"
    plan: ool cf chs cf cf cf cf chr cf ior
    goal: O-844
    kinds: [goal-only, polite, names, halls]
  - id: hos-03
    start: R-103
    instruction: "Exit room 103 and turn left. In the lobby go left, follow that corridor all the way to the next lobby and go left again. It's the second door on your left."
    plan: ool cf chl cf cf cf cf chl cf cf iol
    goal: O-841
    kinds: [halls, ordinals, names]
  - id: hos-04
    start: O-836
    instruction: "Turn left out of 836 and go into the toilets on your right, the ones by the TV."
    plan: ool cf ior
    goal: B-83
    kinds: [landmarks, simple, names]
  - id: hos-05
    start: O-837
    instruction: "Go right out of 837, pass the TV and take the first door on the left after it."
    plan: oor cf cf iol
    goal: O-838
    kinds: [landmarks, ordinals, names]
  - id: hos-06
    start: R-106
    instruction: "Leave x-ray and turn right, walk up to the lobby, then go left - sorry, I mean straight across - and it's the last door on your left."
    plan: oor cf cf chs cf cf cf iol
    goal: R-105
    kinds: [correction, halls, last, names]
  - id: hos-07
    start: O-840
    instruction: "ok so um you go out and turn left, and when you get to the lobby you go right, and then uh it's the second door on your right, that's the day room"
    plan: ool cf chr cf cf ior
    goal: R-107
    kinds: [spoken, halls, ordinals, names, lowercase]
  - id: hos-08
    start: K-81
    instruction: "R, lobby L, 2nd R"
    plan: oor cf chl cf cf ior
    goal: R-104
    kinds: [terse, halls, ordinals]
  - id: hos-09
    start: O-833
    instruction: "Leave the ward manager's office, walk back down to the lobby and go straight through it; skip the first door on the left and enter the next one."
    plan: ool cf cf cf chs cf cf iol
    goal: R-106
    kinds: [cardinals, halls, next, names, ordinals]
  - id: hos-10
    start: R-111
    instruction: "Go from the blood lab to the office across the corridor."
    plan: oio
    goal: O-834
    kinds: [across, names, simple]
  - id: hos-11
    start: O-846
    instruction: "Good morning. There's a patient waiting in room 102 who needs these forms, so please bring them over from here. Turn left as you come out of this office and walk up to the small lobby at the top of this corridor. Turn left in the lobby and follow the long corridor past the day room until you reach the big lobby at the other end. There, bear right into the ward corridor; room 102 is the first door on the left."
    plan: ool cf cf chl cf cf cf cf chr cf iol
    goal: R-102
    kinds: [long, halls, ordinals, names, polite]
  - id: hos-12
    start: O-843
    instruction: "You exit from the office and go to right. In the lobby you take the left, you walk all the long corridor until the other lobby, there you go straight and the kitchen is the first door of left hand."
    plan: oor cf chl cf cf cf cf chs cf iol
    goal: K-81
    kinds: [non-native, halls, names, ordinals]
  - id: hos-13
    start: R-108
    instruction: "trun rihgt out of the room, at the lobby go strait on and then its the secnd door on you're right"
    plan: oor cf chs cf cf ior
    goal: O-846
    kinds: [typos, lowercase, halls, ordinals]
  - id: hos-14
    start: O-835
    instruction: "Exit left and go left through the lobby into the corridor to the lifts. The room you want is on the right, not the first door but the second."
    plan: ool cf cf chl cf cf ior
    goal: R-101
    kinds: [negation, halls, ordinals]
  - id: hos-15
    start: O-838
    instruction: "out of 838 go left, then right at the lobby, first door on the left"
    plan: ool cf chr cf iol
    goal: O-843
    kinds: [lowercase, halls, ordinals, names]
  - id: hos-16
    start: R-104
    instruction: "Come out of 104 and go left down to the lobby. Turn right there and go to the end of that corridor; it's the last door on the left."
    plan: ool cf cf chr cf cf iol
    goal: O-831
    kinds: [last, dead-end, halls, names]
  - id: hos-17
    start: R-110
    instruction: "xray asap"
    plan: oor cf cf cf chr cf cf cf cf chl cf cf iol
    goal: R-106
    kinds: [goal-only, terse, lowercase, names, halls]
  - id: hos-18
    start: O-841
    instruction: "Turn right out of 841; it's the next door on your left."
    plan: oor cf iol
    goal: O-840
    kinds: [next, simple, names]
  - id: hos-19
    start: O-842
    instruction: "Exit 842 to the left and enter the door on your right just past the clock."
    plan: ool cf cf ior
    goal: R-108
    kinds: [landmarks, names]
  - id: hos-20
    start: R-101
    instruction: "From the waiting room head for the lobby and go left through it. Take the first door on the right after the toilets."
    plan: ool cf cf chl cf cf cf ior
    goal: O-833
    kinds: [named-anchor, halls, names, ordinals]
  - id: hos-21
    start: O-839
    instruction: "Pop across to the office opposite yours."
    plan: oio
    goal: O-838
    kinds: [across, simple]
  - id: hos-22
    start: O-834
    instruction: "Go out of 834 to the left, in the lobby turn right into the long corridor and enter the third door on the left."
    plan: ool cf chr cf cf cf iol
    goal: O-838
    kinds: [halls, ordinals, names]
  - id: hos-23
    start: O-844
    instruction: "Leave the pharmacy turning left, go straight through the lobby up the corridor opposite and enter the last door on the left."
    plan: ool cf chs cf cf cf iol
    goal: R-110
    kinds: [halls, last, names]
  - id: hos-24
    start: O-845
    instruction: "Hello, could you bring this to the day room? Thanks!"
    plan: oor cf cf chl cf cf ior
    goal: R-107
    kinds: [goal-only, polite, names, halls]
