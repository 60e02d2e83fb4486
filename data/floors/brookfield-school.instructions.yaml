map: brookfield-school.map.yaml
notes:
  - "Held out (README.md): written blind, gold plans by hand before any model saw them."
instructions:
  - id: sch-01
    start: O-901
    instruction: "Exit the school office, turn left and go into the first room on your left."
    plan: ool cf iol
    goal: R-131
    kinds: [simple, names, ordinals]
  - id: sch-02
    start: R-131
    instruction: "Leave room 131 to the left, turn left at the crossroads and the canteen is at the end on the right."
    plan: ool cf lt cf cf ior
    goal: R-140
    kinds: [turns, last, names, side-corridors]
  - id: sch-03
    start: R-139
    instruction: "Come out of 139 and turn left, go straight over the crossroads and into the library, the last door on the left."
    plan: ool cf sp cf cf iol
    goal: R-141
    kinds: [turns, last, names, side-corridors]
  - id: sch-04
    start: R-133
    instruction: "Out of 133 turn left and walk to the end of the corridor. At the T turn left; the art room is the first door on the right."
    plan: ool cf cf cf cf lt cf ior
    goal: R-144
    kinds: [turns, ordinals, names, side-corridors]
  - id: sch-05
    start: R-136
    instruction: "Turn right out of your classroom, right again at the end, then the second door on your left."
    plan: oor cf cf rt cf cf iol
    goal: O-909
    kinds: [turns, ordinals, side-corridors]
  - id: sch-06
    start: O-902
    instruction: "Leave the head teacher's office turning right and enter the fifth door on the left."
    plan: oor cf cf cf cf cf cf iol
    goal: R-146
    kinds: [ordinals, high-ordinals, side-corridors, names]
  - id: sch-07
    start: R-132
    instruction: "From 132 go right, skip three doors on your right and go into the next one."
    plan: oor cf cf cf cf cf ior
    goal: R-137
    kinds: [cardinals, next, side-corridors, names]
  - id: sch-08
    start: O-904
    instruction: "Leave the staff room to the left and turn right at the crossroads. The room you want is on the left, but it's not the first door on the left - it's the one after."
    plan: ool cf rt cf cf iol
    goal: B-86
    kinds: [negation, turns, ordinals, names, side-corridors]
  - id: sch-09
    start: R-135
    instruction: "Go right out of 135 - no, sorry, left - and at the end turn right; the science lab is the last door on the right."
    plan: ool cf cf rt cf cf ior
    goal: R-147
    kinds: [correction, turns, last, names, side-corridors]
  - id: sch-10
    start: R-141
    instruction: "ok so like you come out of the library and go right, up to where the corridors cross, and then you go left, and it's, um, the second door on your right, the school office"
    plan: oor cf cf lt cf cf ior
    goal: O-901
    kinds: [spoken, turns, ordinals, names, lowercase, side-corridors]
  - id: sch-11
    start: R-144
    instruction: "nurse's office please"
    plan: ool cf rt cf cf cf cf cf lt cf iol
    goal: O-903
    kinds: [goal-only, names, polite, lowercase, turns, side-corridors]
  - id: sch-12
    start: R-132
    instruction: "Exit 132, turn right, go across the crossroads and take the door on the left by the clock."
    plan: oor cf cf iol
    goal: R-133
    kinds: [landmarks, side-corridors, names]
  - id: sch-13
    start: O-907
    instruction: "Out of 907 go right, and at the junction turn right, then take the first door on your right after the lockers."
    plan: oor cf rt cf cf ior
    goal: R-135
    kinds: [landmarks, turns, ordinals, names, side-corridors]
  - id: sch-14
    start: R-147
    instruction: "Leave the science lab, turn left, keep going past the corridor on your left and go into the last door on the right."
    plan: ool cf cf cf cf ior
    goal: O-910
    kinds: [side-corridors, last, dead-end, names]
  - id: sch-15
    start: B-86
    instruction: "exit teh toilets and go rihgt, at the crosroads go left and its the frist door on the rigth"
    plan: oor cf cf lt cf ior
    goal: O-904
    kinds: [typos, lowercase, turns, ordinals, names, side-corridors]
  - id: sch-16
    start: R-138
    instruction: "I need you to collect a box from Mr Patel's office. He's in the far corner of the building. Turn right when you leave this classroom and go down to the crossroads, then turn left onto the main corridor. Follow it all the way along, past the toilets and the music room, until it ends at the big window. Turn left there and walk to the end; his office is the last door on the left."
    plan: oor cf lt cf cf cf cf cf lt cf cf iol
    goal: O-908
    kinds: [long, turns, last, side-corridors, names]
  - id: sch-17
    start: R-143
    instruction: "Go to the office across from your room."
    plan: oio
    goal: O-906
    kinds: [across, simple]
  - id: sch-18
    start: O-905
    instruction: "You go out of office to left, walking until crossing, there go straight, the kitchen is at the end, door of left hand."
    plan: ool cf cf sp cf cf iol
    goal: K-84
    kinds: [non-native, turns, last, names, side-corridors]
  - id: sch-19
    start: R-140
    instruction: "L out, L at the crossing, 4th R"
    plan: ool cf cf lt cf cf cf cf ior
    goal: R-137
    kinds: [terse, turns, ordinals, high-ordinals, side-corridors]
  - id: sch-20
    start: O-909
    instruction: "Go right out of 909, turn left at the main corridor and take the second door on your right after the toilets."
    plan: oor cf cf lt cf cf cf cf cf cf ior
    goal: R-131
    kinds: [named-anchor, turns, ordinals, side-corridors, names]
  - id: sch-21
    start: O-906
    instruction: "Take me to the head teacher's office."
    plan: ool cf lt cf cf cf cf cf cf cf iol
    goal: O-902
    kinds: [goal-only, names, turns, side-corridors]
  - id: sch-22
    start: O-903
    instruction: "Turn right out of the nurse's room, go straight over the crossroads and take the next door on the left."
    plan: oor cf sp cf iol
    goal: R-138
    kinds: [next, turns, names, side-corridors]
  - id: sch-23
    start: B-87
    instruction: "Hi robot, could you please go to room 143? Leave the toilets turning right, go to the end and turn right, it's the first door on your left."
    plan: oor cf cf cf rt cf iol
    goal: R-143
    kinds: [polite, turns, names, ordinals, side-corridors]
  - id: sch-24
    start: R-131
    instruction: "left out of 131, right at the crossroads and go to the dead end, door on the right"
    plan: ool cf rt cf cf ior
    goal: O-905
    kinds: [lowercase, dead-end, turns, last, names, side-corridors]
