<scenario name="flat_lateral_0.4kmh" duration="14" version="1" expect="pass">
  <description>Side steps to the left at 0.4 km/h: every 0.6 s (0.1 s
    double support) the left foot steps out to 0.32 m from the right one and the right foot
    closes to 0.18 m, 0.14 m sideways per pair, eight pairs. Only format v1's gait is written.
    Wider steps at this cadence pass up to 0.38 m (0.61 km/h); at 0.40 m the knee of the leg
    stepping out needs more than its 5.236 rad/s at step 1 and the plan is refused.</description>
  <gait step_time="0.6" double_support="0.1" swing_height="0.025" preview="1.6"/>
  <walk>
    <step lx="0" ly="0.32"/>
    <step lx="0" ly="0.18"/>
    <step lx="0" ly="0.32"/>
    <step lx="0" ly="0.18"/>
    <step lx="0" ly="0.32"/>
    <step lx="0" ly="0.18"/>
    <step lx="0" ly="0.32"/>
    <step lx="0" ly="0.18"/>
    <step lx="0" ly="0.32"/>
    <step lx="0" ly="0.18"/>
    <step lx="0" ly="0.32"/>
    <step lx="0" ly="0.18"/>
    <step lx="0" ly="0.32"/>
    <step lx="0" ly="0.18"/>
    <step lx="0" ly="0.32"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict"
            max_torque_ratio="1.0" max_final_error="0.10"/>
  <video camera="front"/>
</scenario>
