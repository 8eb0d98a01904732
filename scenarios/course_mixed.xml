<scenario name="course_mixed" duration="60" version="1" expect="pass">
  <description>One walk over a 5 deg ramp (0.8 m, up 0.07 m) onto a 0.6 m platform, up four
    6 cm stairs of 0.30 m tread a tread at a time, and a 60 deg left curve on the landing at
    0.31 m, every landing's height and pitch from the terrain under it (terrain="follow").
    One gait serves the whole walk, so it is a compromise between stairs_up_6cm's and the
    ramps': 1.2 s steps with 25 deg of toe-off and the COM rise onto each tread 0.2 s late (the
    stairs), the pelvis leaning 1.3 x the slope on the ramp (its stance ankle) and the ZMP
    point 6.5 cm behind the sole centre (7 cm holds the ZMP on the foot straddling the ramp's
    top edge; 5-6 cm breaks the stairs' ankle or knee torque), the COM plane at 0.7435 m
    (0.745 breaks the knee torque at the first lead step). Landings keep their toe 2.5 cm
    short of a riser; as in stairs_up_6cm each swing onto a higher tread rises alone for its
    first 8 % and the pelvis leans 5 deg while the feet stand on two treads (without the
    lift the toes met the risers). A narrow fit: lean 1.3 with com_height 0.7435-0.744 and 1.35 with 0.7435
    pass (1.35 with 0.744: 1.03 x nominal hip pitch torque), and 0.085 or 0.095 m ramp steps put
    the feet where the stairs' nosings catch them.</description>
  <terrain>
    <ramp x="0.6" length="0.8" width="1.6" angle_deg="5"/>
    <box pos="1.7 0 0.035" size="0.3 0.8 0.035"/>
    <stairs x="2.0" z="0.07" count="4" rise="0.06" tread="0.30" width="1.6"/>
    <box pos="3.8 0 0.155" size="0.6 1.0 0.155"/>
  </terrain>
  <gait shaping="off" step_time="1.2" double_support="0.2" com_height="0.7435" com_height_lag="0.2"
        toe_off_deg="25" toe_off_peak="0.3" toe_off_end="0.95" toe_off_lead="0.1"
        zmp_offset_x="-0.065" swing_height="0.05" torso_lean_up="1.3"
        swing_vertical="0.08" torso_lean_stairs_deg="5"/>
  <walk terrain="follow" riser_clearance="0.025">
    <step lx="0.09" ly="0.18" repeat="20"/>
    <step lx="0.02" ly="0.18"/>
    <step lx="0" ly="0.18"/>
    <step lx="0.265" ly="0.18"/>
    <step lx="0.035" ly="0.18"/>
    <step lx="0.265" ly="0.18"/>
    <step lx="0.035" ly="0.18"/>
    <step lx="0.265" ly="0.18"/>
    <step lx="0.035" ly="0.18"/>
    <step lx="0.265" ly="0.18"/>
    <step lx="0.035" ly="0.18"/>
    <step lx="0.1" ly="0.18" repeat="2"/>
    <step lx="0.08" ly="0.18" yaw_deg="10" repeat="6"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict"
            max_torque_ratio="1.0" max_final_error="0.10"/>
  <video camera="follow"/>
</scenario>
