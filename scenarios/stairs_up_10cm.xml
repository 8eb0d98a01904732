<scenario name="stairs_up_10cm" duration="40" version="1" expect="pass">
  <description>Four stairs of 10 cm rise and 0.30 m tread, then the landing at
    0.4 m, climbed a tread at a time like stairs_up_6cm: the left foot leads 0.265 m onto each
    tread, the right follows 0.035 m ahead of it, every landing's height from the terrain
    (terrain="follow"). What 10 cm needs beyond the 6 cm gait, each measured against the plan
    check and the run:
    - each swing onto a higher tread rises alone for its first 14 % (swing_vertical): its
      toe, lifted 2.5 cm short of the riser, clears the nosing before it moves over it
      (moving all the way, the plan puts it 45 mm into the riser);
    - the pelvis leans 7 deg forward while the feet stand on two treads
      (torso_lean_stairs_deg): the hips stay back, so the trailing ankle, flat on the tread
      below, stays inside -25 deg as the body moves over the lead foot (upright the plan
      breaks it, and the knee's torque); 4 deg passes at 0.98 x nominal knee torque, 9 deg
      takes the lead hip's pitch torque to 1.01 x in the run;
    - the COM plane at 0.749 m rises onto each tread 0.3 s late (com_height_lag), once the
      trailing heel is up (0.15 s late, the trailing leg cannot reach the tread below: its
      knee would have to bend past straight);
    - a low apex (3 cm above the higher tread; 5 cm takes the swing knee to 104 deg), 27 deg
      of toe-off, 1.24 s steps, the ZMP point 6.5 cm behind the sole centre, feet 0.175 m
      apart (at 0.18 m the swing ankle's roll comes within 0.75 deg of its 20).
    The gait came from a random search of drafts against the plan check (431 drafts, 8 fit),
    refined in closed loop. The stairs may sit 2 cm nearer or further.</description>
  <terrain>
    <stairs x="0.6" count="4" rise="0.10" tread="0.30" width="1.6"/>
    <box pos="2.4 0 0.2" size="0.6 0.8 0.2"/>
  </terrain>
  <gait shaping="off" step_time="1.24" double_support="0.2" com_height="0.749" com_height_lag="0.3"
        toe_off_deg="27" toe_off_peak="0.32" toe_off_end="0.93" toe_off_lead="0.1"
        zmp_offset_x="-0.065" swing_height="0.03" swing_vertical="0.14"
        torso_lean_stairs_deg="7"/>
  <walk terrain="follow" riser_clearance="0.025">
    <step lx="0.1" ly="0.175" repeat="4"/>
    <step lx="0.02" ly="0.175"/>
    <step lx="0" ly="0.175"/>
    <step lx="0.265" ly="0.175"/>
    <step lx="0.035" ly="0.175"/>
    <step lx="0.265" ly="0.175"/>
    <step lx="0.035" ly="0.175"/>
    <step lx="0.265" ly="0.175"/>
    <step lx="0.035" ly="0.175"/>
    <step lx="0.265" ly="0.175"/>
    <step lx="0.035" ly="0.175"/>
    <step lx="0.1" ly="0.175" repeat="2"/>
    <step lx="0" ly="0.175"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict"
            max_torque_ratio="1.0" max_final_error="0.10"/>
  <video camera="side"/>
</scenario>
