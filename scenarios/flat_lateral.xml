<scenario name="flat_lateral" duration="16" version="1" expect="pass">
  <description>Side steps to the left: the left foot steps out to 0.26 m, the right one closes to 0.18 m; 0.08 m sideways per pair, six pairs.</description>
  <gait step_time="0.8" double_support="0.1" swing_height="0.025" preview="1.6"/>
  <walk>
    <step lx="0" ly="0.26"/>
    <step lx="0" ly="0.18"/>
    <step lx="0" ly="0.26"/>
    <step lx="0" ly="0.18"/>
    <step lx="0" ly="0.26"/>
    <step lx="0" ly="0.18"/>
    <step lx="0" ly="0.26"/>
    <step lx="0" ly="0.18"/>
    <step lx="0" ly="0.26"/>
    <step lx="0" ly="0.18"/>
    <step lx="0" ly="0.26"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
</scenario>
