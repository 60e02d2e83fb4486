# Instructions on startup-loft.map.yaml, each with its gold plan written by hand (data/floors/README.md).
# Register tags (careful, spoken, non-native, terse, polite, lowercase, typos) sit beside the
# content kinds. Goal-only requests carry the gold plan that is shortest from the start; they are
# tagged goal-only and names only, not with the turns or halls their plan happens to take.
map: startup-loft.map.yaml
instructions:
  - id: loft-01
    start: O-910
    instruction: Exit office 910 and turn left. Gemini is the first door on your right.
    plan: ool cf ior
    goal: R-92
    kinds: [simple, names, ordinals]
  - id: loft-02
    start: R-91
    instruction: okay so from apollo you go out and to the left and uh walk through the open area straight across and voyager's gonna be the second door on your left
    plan: ool cf cf chs cf iol
    goal: R-94
    kinds: [names, halls, after-turn, ordinals, spoken, lowercase]
  - id: loft-03
    start: O-923
    instruction: out L, open plan, R, 3rd L
    plan: ool cf chr cf cf iol
    goal: O-911
    kinds: [halls, after-turn, ordinals, terse]
  - id: loft-04
    start: O-902
    instruction: Go out from office 902 to right, go until end of corridor. The games room is there on the left side.
    plan: oor cf cf cf cf iol
    goal: R-96
    kinds: [names, last, dead-end, non-native]
  - id: loft-05
    start: O-908
    instruction: Could you please show our visitor to the Mercury room? Thanks!
    plan: oor cf cf cf cf cf rt cf cf iol
    goal: R-93
    kinds: [goal-only, names, polite]
  - id: loft-06
    start: R-95
    instruction: Come out of the phone booth and turn right, into the open-plan area. Walk across it and take the corridor on the far side, straight ahead, not the one on your left. You'll pass Voyager on your left and then the sofa; keep going past the bikes until the corridor ends at a T. Turn right there, and the focus room is the last door on your left, at the end.
    plan: oor chs cf cf cf cf rt cf cf iol
    goal: R-98
    kinds: [long, halls, turns, negation, last, dead-end, names, side-corridors, careful]
  - id: loft-07
    start: K-91
    instruction: frm the kitchin turn rigth and its the fith door on you're right, office 907
    plan: oor cf cf cf cf cf ior
    goal: O-907
    kinds: [high-ordinals, ordinals, names, typos, lowercase]
  - id: loft-08
    start: O-908
    instruction: from office 908 go right, walk past two doors on your left and take the next one
    plan: oor cf cf cf iol
    goal: O-913
    kinds: [cardinals, next, names, lowercase]
  - id: loft-09
    start: R-92
    instruction: Come out of Gemini, turn right into the open-plan area and then go right. Pass the kitchen; you want the second door after it on the same side.
    plan: oor chr cf cf ior
    goal: R-91
    kinds: [named-anchor, halls, after-turn, ordinals, names]
  - id: loft-10
    start: O-912
    instruction: Exit office 912 and turn right. At the end of the corridor turn right; Mercury is the second door on your left.
    plan: oor cf cf cf rt cf cf iol
    goal: R-93
    kinds: [turns, after-turn, ordinals, names]
  - id: loft-11
    start: O-920
    instruction: okay um so you come out of nine twenty and go left and then round the corner to the left and it's like the fourth door on the right nine oh nine
    plan: ool cf cf cf cf lt cf cf cf cf ior
    goal: O-909
    kinds: [turns, after-turn, high-ordinals, ordinals, names, spoken, lowercase]
  - id: loft-12
    start: O-916
    instruction: server room pls
    plan: ool cf cf cf iol
    goal: R-97
    kinds: [goal-only, names, terse, lowercase]
  - id: loft-13
    start: R-95
    instruction: Go from the phone booth straight across into the kitchen.
    plan: oio
    goal: K-91
    kinds: [across, names, simple]
  - id: loft-14
    start: O-921
    instruction: Exit office 921 and make right. In open area not go straight, turn on right side. Enter in first door on the left.
    plan: oor chr iol
    goal: R-92
    kinds: [negation, halls, after-turn, ordinals, names, non-native]
  - id: loft-15
    start: O-918
    instruction: leave office 918 go left and take the last door on the right before the corner
    plan: ool cf ior
    goal: O-916
    kinds: [last, names, simple, lowercase]
  - id: loft-16
    start: R-96
    instruction: Leaving the games room, turn right and walk back up the corridor towards the open-plan area; you'll pass the toilets and Apollo on the way. In the open area, bear left into the corridor going north, the one past Gemini with the printer. Follow it all the way up to where it turns a corner to the right, go round the corner, and carry on to the very end. The server room is the last door on your left.
    plan: oor cf cf cf cf cf chl cf cf cf cf cf rt cf cf cf cf iol
    goal: R-97
    kinds: [long, halls, turns, last, dead-end, names, careful]
  - id: loft-17
    start: O-906
    instruction: Where is the phone booth? I want make a call.
    plan: ool cf cf cf cf ior
    goal: R-95
    kinds: [goal-only, names, non-native]
  - id: loft-18
    start: O-904
    instruction: Come out of office 904 and turn left. Take the door right after the whiteboard, on your left.
    plan: ool cf cf iol
    goal: O-902
    kinds: [landmarks, next, names]
  - id: loft-19
    start: K-91
    instruction: Would you mind bringing these cables to office 926? From the kitchen turn left into the open area and take the corridor on your left - no wait, sorry, the one straight ahead. It's the door on the right by the bikes. Thanks!
    plan: ool chs cf cf cf ior
    goal: O-926
    kinds: [correction, halls, landmarks, names, polite]
  - id: loft-20
    start: O-925
    instruction: trun rigth out of 925, at the T go rigth, its the dorr next to the focus room on the same side
    plan: oor cf cf rt cf iol
    goal: B-93
    kinds: [named-anchor, turns, side-corridors, names, typos]
  - id: loft-21
    start: R-99
    instruction: um so just go across from the mail room into the snack bar
    plan: oio
    goal: K-92
    kinds: [across, names, simple, spoken, lowercase]
  - id: loft-22
    start: O-927
    instruction: From office 927, down at the bottom of the short corridor, turn left and walk up to the opening on your left. Turn left there into the corridor with the bikes and the sofa, and follow it back to the open-plan area. Go straight across the open area into the corridor opposite, the one with the kitchen at its start. Count the doors on your right from the kitchen on; office 904 is the fourth, just past Apollo.
    plan: ool cf cf lt cf cf cf cf chs cf cf cf ior
    goal: O-904
    kinds: [long, turns, halls, after-turn, high-ordinals, ordinals, named-anchor, names, side-corridors, careful]
  - id: loft-23
    start: O-903
    instruction: "903: out R, straight over open plan, L at the T, last R"
    plan: oor cf cf chs cf cf cf cf lt cf ior
    goal: K-92
    kinds: [long, turns, halls, last, dead-end, side-corridors, names, terse]
  - id: loft-24
    start: O-916
    instruction: walk out of 916 to the lfet, go past the plant and its 2 doors past it on the rigth
    plan: ool cf cf cf ior
    goal: O-920
    kinds: [landmarks, cardinals, names, typos, lowercase]
  - id: loft-25
    start: O-902
    instruction: Could you please go out of office 902 to the left, bear left across the open area and take the fifth door on the left? Thank you.
    plan: ool cf chl cf cf cf cf iol
    goal: O-915
    kinds: [halls, after-turn, high-ordinals, ordinals, names, polite]
  - id: loft-26
    start: R-95
    instruction: From phone booth go to left and skip two doors on left side, third one is your office.
    plan: ool cf cf cf iol
    goal: O-905
    kinds: [cardinals, ordinals, names, non-native]
  - id: loft-27
    start: O-928
    instruction: come out of office 928 and go left, at the junction don't turn, keep going, and the mail room is at the end on the left
    plan: ool cf cf iol
    goal: R-99
    kinds: [negation, side-corridors, last, dead-end, names, lowercase]
  - id: loft-28
    start: O-924
    instruction: hey can you take me to the games room
    plan: oor cf cf chs cf cf cf cf cf iol
    goal: R-96
    kinds: [goal-only, names, spoken, lowercase]
  - id: loft-29
    start: O-914
    instruction: Leave office 914, turn right and go round the corner. Take the third door on your right - wait, no, the second.
    plan: oor cf rt cf cf ior
    goal: O-918
    kinds: [correction, turns, after-turn, ordinals, names]
  - id: loft-30
    start: O-922
    instruction: Exit office 922 to the right; the office opposite Voyager is the one.
    plan: oor cf ior
    goal: O-923
    kinds: [named-anchor, across, names, simple]
