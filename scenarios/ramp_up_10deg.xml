<scenario name="ramp_up_10deg" duration="34" version="1" expect="pass">
  <description>Flat floor, up a 10 deg ramp (0.8 m, the 0.14 m rise of the 5 deg ramps) and
    0.65 m on along the platform at its top in 0.08 m steps of 0.85 s, every landing's rise and
    pitch taken from the terrain under it (terrain="follow"). The pelvis leans forward 1.05 x
    the slope under the feet (torso_lean_up: 10.5 deg on the ramp), so the hips sit back and
    the stance ankle stays inside its -25 deg; the COM plane 4 mm below the standing 0.753 m,
    so the trailing leg still reaches its foot at the end of each stance; the heel rises
    through the whole double support, with 20 deg of toe-off; landings keep their ZMP point
    5 cm inside the face they rest on (edge_clearance), so the foot that lands across the top
    edge is not balanced on it. A narrow fit (README, issue 5): with the foot force control,
    lean 1.05-1.1, com_height 0.748-0.749 and 0.85-0.9 s steps passed, at 0.97-0.99 x nominal
    hip pitch torque and 8.8-9.5 cm of final error (the soles crept down the slope); today this
    gait keeps 30.4 mm, 0.978 x r_hip_pitch and 4.0 cm (scenarios/baseline.json).</description>
  <terrain>
    <ramp x="0.6" length="0.8" width="1.6" angle_deg="10"/>
    <box pos="2.4 0 0.0705" size="1.0 0.8 0.0705"/>
  </terrain>
  <gait shaping="off" step_time="0.85" double_support="0.1" com_height="0.749" toe_off_deg="20"
        toe_off_lead="0.1" zmp_offset_x="-0.04" swing_height="0.025" preview="1.6"
        torso_lean_up="1.05"/>
  <walk terrain="follow" edge_clearance="0.05">
    <step lx="0.06" ly="0.18"/>
    <step lx="0.08" ly="0.18" repeat="25"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict"
            max_torque_ratio="1.0" max_final_error="0.10"/>
  <video camera="side"/>
</scenario>
