<scenario name="stairs_up_10cm" duration="40" version="1" expect="pass">
  <description>Four stairs of 10 cm rise and 0.30 m tread, climbed a tread at a time on the
    footholds of stairs_up_6cm.
    Only format v1's gait is written: the planner shapes the toe-off, the ZMP point, the COM
    lag, the swing's vertical share and the lean (`rh1bench plan` prints each choice).</description>
  <terrain>
    <stairs x="0.6" count="4" rise="0.10" tread="0.30" width="1.6"/>
    <box pos="2.4 0 0.2" size="0.6 0.8 0.2"/>
  </terrain>
  <gait step_time="1.24" double_support="0.2" com_height="0.749" swing_height="0.03"/>
  <walk terrain="follow">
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
