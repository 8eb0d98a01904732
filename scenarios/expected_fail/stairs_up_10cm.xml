<scenario name="stairs_up_10cm" duration="40" version="1" expect="fail" expect_reason="joint_limits">
  <description>stairs_up_6cm's walk and gait on four 10 cm stairs (0.30 m treads). The plan check
    refuses it: leading onto a tread 10 cm up, the swing foot (25 deg toe-off, pitched late
    into the swing) needs more than the ankle roll's 20 deg; lower COM planes, slower steps and
    later COM rises break the same joint or the knee's torque (7 cm fits the plan in a narrow
    band but touches the lead heel at each trailing lift-off in closed loop; README, stairs).
    Kept here as the measured edge of the envelope.</description>
  <terrain>
    <stairs x="0.6" count="4" rise="0.10" tread="0.30" width="1.6"/>
    <box pos="2.4 0 0.2" size="0.6 0.8 0.2"/>
  </terrain>
  <gait step_time="1.2" double_support="0.2" com_height="0.74" com_height_lag="0.15"
        toe_off_deg="25" toe_off_peak="0.3" toe_off_end="0.95" toe_off_lead="0.1"
        zmp_offset_x="-0.07" swing_height="0.05"/>
  <walk terrain="follow" riser_clearance="0.025">
    <step lx="0.1" ly="0.18" repeat="4"/>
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
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict"
            max_torque_ratio="1.0" max_final_error="0.10"/>
  <video camera="side"/>
</scenario>
