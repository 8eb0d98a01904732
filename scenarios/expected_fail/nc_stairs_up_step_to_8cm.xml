<scenario name="nc_stairs_up_step_to_8cm" duration="30" version="1" expect="fail" expect_reason="joint_limits">
  <description>Up four 8 cm stairs (0.30 m treads) with a step-to gait: the left foot steps
    onto each tread, the right one joins it. A finding about the planner: shaped, the
    first 0.30 m lead step puts the left foot out of reach (0.580 m from the hip at 2.12 s),
    and no step time up to twice the asked fits (the plan check's nearest-fit search, which adds
    that on flat ground only steps of 0.180 m fit: the steps bind, not the stairs); at 5, 6
    and 7 cm a foot is out of reach too (at 5 cm the right one at 4.68 s). The lead here is 0.30 m ahead of a foot 0.15 m behind the other. From
    feet closed before the first riser (newcomer/nc_stairs_up_step_to_5cm and _10cm) a
    tread-long lead passes at 5-10 cm on 0.27 m treads.
    The suite's stairs_up_5cm/6cm/10cm (lead 0.265 m, follow 0.035 m) pass. Written from the format v1 reference alone, as a
    newcomer would: only v1's gait attributes, the planner shapes the rest.</description>
  <terrain>
    <stairs x="0.45" count="4" rise="0.08" tread="0.30" width="1.6"/>
    <box pos="2.35 0 0.16" size="0.7 0.8 0.16"/>
  </terrain>
  <gait step_time="1.2" double_support="0.2" swing_height="0.04"/>
  <walk terrain="follow">
    <step lx="0.15" ly="0.18"/>
    <step lx="0.15" ly="0.18"/>
    <step lx="0.30" ly="0.18"/>
    <step lx="0" ly="0.18"/>
    <step lx="0.30" ly="0.18"/>
    <step lx="0" ly="0.18"/>
    <step lx="0.30" ly="0.18"/>
    <step lx="0" ly="0.18"/>
    <step lx="0.30" ly="0.18"/>
    <step lx="0" ly="0.18"/>
    <step lx="0.30" ly="0.18"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
  <video camera="side"/>
</scenario>
