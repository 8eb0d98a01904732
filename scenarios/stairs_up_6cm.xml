<scenario name="stairs_up_6cm" duration="34" version="1" expect="pass">
  <description>Four stairs of 6 cm rise and 0.30 m tread, then the landing at 0.24 m, climbed a
    tread at a time: the left foot leads 0.265 m onto each tread (its heel 2 cm past the
    nosing), the right follows 0.035 m ahead of it.
    Only format v1's gait is written: the planner shapes the toe-off, the ZMP point, the COM
    lag, the swing's vertical share and the lean (`rh1bench plan` prints each choice).</description>
  <terrain>
    <stairs x="0.6" count="4" rise="0.06" tread="0.30" width="1.6"/>
    <box pos="2.4 0 0.12" size="0.6 0.8 0.12"/>
  </terrain>
  <gait step_time="1.2" double_support="0.2" com_height="0.74" swing_height="0.05"/>
  <walk terrain="follow">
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
