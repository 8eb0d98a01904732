<scenario name="flat_diagonal" duration="18" version="1" expect="pass">
  <description>Diagonal walking (paper Fig. 7a): forward 0.10 m per step while side-stepping to the left, 0.08 m per pair.</description>
  <gait step_time="0.8" double_support="0.1" swing_height="0.025" preview="1.6"/>
  <walk>
    <step lx="0.05" ly="0.26"/>
    <step lx="0.10" ly="0.18"/>
    <step lx="0.10" ly="0.26"/>
    <step lx="0.10" ly="0.18"/>
    <step lx="0.10" ly="0.26"/>
    <step lx="0.10" ly="0.18"/>
    <step lx="0.10" ly="0.26"/>
    <step lx="0.10" ly="0.18"/>
    <step lx="0.10" ly="0.26"/>
    <step lx="0.10" ly="0.18"/>
    <step lx="0.10" ly="0.26"/>
    <step lx="0.05" ly="0.18"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
</scenario>
