<scenario name="stairs_down_10.5cm" duration="34" version="1" expect="pass">
  <description>Down four 10.5 cm stairs walking backwards, on stairs_down_10cm's footholds
    (the climb's in reverse). Above 10 cm the support knee lowering the body onto the tread
    below binds: 0.97 x its nominal torque here, 0.99 x at 11.2 cm, and at 11.5 cm the
    shaped plan needs 70.44 N.m of its 70.4 at the fourth step and is refused.
    Only format v1's gait is written: the planner shapes the toe-off, the ZMP point, the COM
    lag, the swing's vertical share and the lean (`rh1bench plan` prints each choice).</description>
  <terrain>
    <stairs x="-1.195" count="4" rise="0.105" tread="0.30" width="1.6"/>
    <box pos="0.605 0 0.21" size="0.6 0.8 0.21"/>
  </terrain>
  <gait step_time="1.25" double_support="0.2" com_height="0.753" swing_height="0.028"/>
  <walk terrain="follow">
    <step lx="-0.1" ly="0.171" repeat="2"/>
    <step lx="-0.035" ly="0.171"/>
    <step lx="-0.265" ly="0.171"/>
    <step lx="-0.035" ly="0.171"/>
    <step lx="-0.265" ly="0.171"/>
    <step lx="-0.035" ly="0.171"/>
    <step lx="-0.265" ly="0.171"/>
    <step lx="-0.035" ly="0.171"/>
    <step lx="-0.265" ly="0.171"/>
    <step lx="0" ly="0.171"/>
    <step lx="-0.02" ly="0.171"/>
    <step lx="-0.1" ly="0.171" repeat="4"/>
    <step lx="0" ly="0.171"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict"
            max_torque_ratio="1.0" max_final_error="0.10"/>
</scenario>
