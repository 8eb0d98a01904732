<scenario name="nc_stairs_up_step_to_10cm" duration="28" version="1" expect="pass">
  <description>Up four 10 cm stairs (0.27 m treads) with a step-to gait, as
    nc_stairs_up_step_to_5cm climbs 5 cm ones: the feet close before the first riser, then the
    left foot steps a tread onto each stair and the right one joins it. Written from the format
    v1 reference alone, as a newcomer would. The highest such climb that passes: at 11 cm the
    plan check refuses it (l_knee_pitch 71.0 N.m against its 70.4 at the first step up).</description>
  <terrain>
    <stairs x="0.60" count="4" rise="0.10" tread="0.27" width="1.6"/>
    <box pos="2.28 0 0.2" size="0.6 0.8 0.2"/>
  </terrain>
  <gait step_time="1.2" double_support="0.2" swing_height="0.04"/>
  <walk terrain="follow">
    <step lx="0.1" ly="0.18" repeat="4"/>
    <step lx="0.02" ly="0.18"/>
    <step lx="0" ly="0.18"/>
    <step lx="0.27" ly="0.18"/>
    <step lx="0" ly="0.18"/>
    <step lx="0.27" ly="0.18"/>
    <step lx="0" ly="0.18"/>
    <step lx="0.27" ly="0.18"/>
    <step lx="0" ly="0.18"/>
    <step lx="0.27" ly="0.18"/>
    <step lx="0" ly="0.18"/>
    <step lx="0.1" ly="0.18" repeat="2"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
  <video camera="side"/>
</scenario>
