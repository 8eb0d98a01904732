<scenario name="nc_stairs_down_backwards_8cm" duration="24" version="1" expect="pass">
  <description>Backwards down four 8 cm stairs of 0.30 m tread from a landing, facing away
    from them, in even 0.10 m steps of 1.4 s. Written from the format v1 reference alone, as
    a newcomer would: only v1's gait attributes, the same step all the way; terrain
    following places each landing on a tread (`rh1bench plan --csv`). Until the landings
    that no near shift clears were moved on the way the step goes (lag/planning/foothold.cpp),
    every step from the landing's end came back beside the other foot: the walk marked time
    at the top and passed without going down. At 1.2 s steps it meets 1.02 x r_hip_pitch;
    6 cm stairs at 1.2 s meet 0 mm of ZMP margin for a tick; three 8 cm stairs from the
    same landing end are refused (a foot out of reach at step 4).</description>
  <terrain>
    <stairs x="-1.2" count="4" rise="0.08" tread="0.30" width="1.6"/>
    <box pos="0.3 0 0.16" size="0.3 0.8 0.16"/>
  </terrain>
  <gait step_time="1.4" double_support="0.2" swing_height="0.05"/>
  <walk terrain="follow">
    <step lx="-0.1" ly="0.18" repeat="13"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
  <video camera="side"/>
</scenario>
