<scenario name="stairs_down_10cm" duration="34" version="1" expect="fail" expect_reason="joint_limits">
  <description>stairs_down_6cm's backward walk and gait on four 10 cm stairs (0.30 m treads): the
    time reverse of expected_fail/stairs_up_10cm, refused by the plan check like it: the
    knee's speed and torque pass their limits on the first step down, the swing ankle's roll
    its 20 deg (21.7) later. Kept here as the measured edge of the envelope; issue 5 asks for
    it to pass.</description>
  <terrain>
    <stairs x="-1.195" count="4" rise="0.10" tread="0.30" width="1.6"/>
    <box pos="0.605 0 0.2" size="0.6 0.8 0.2"/>
  </terrain>
  <gait step_time="1.2" double_support="0.2" com_height="0.74" com_height_lag="0.15"
        toe_off_deg="25" toe_off_peak="0.3" toe_off_end="0.95" toe_off_lead="0.1"
        toe_off_reversed="on" zmp_offset_x="-0.07" swing_height="0.05"/>
  <walk terrain="follow" riser_clearance="0.025">
    <step lx="-0.1" ly="0.18" repeat="2"/>
    <step lx="-0.035" ly="0.18"/>
    <step lx="-0.265" ly="0.18"/>
    <step lx="-0.035" ly="0.18"/>
    <step lx="-0.265" ly="0.18"/>
    <step lx="-0.035" ly="0.18"/>
    <step lx="-0.265" ly="0.18"/>
    <step lx="-0.035" ly="0.18"/>
    <step lx="-0.265" ly="0.18"/>
    <step lx="0" ly="0.18"/>
    <step lx="-0.02" ly="0.18"/>
    <step lx="-0.1" ly="0.18" repeat="4"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict"
            max_torque_ratio="1.0" max_final_error="0.10"/>
</scenario>
