<scenario name="nc_stairs_up_step_to_5cm" duration="28" version="1" expect="pass">
  <description>Up four 5 cm stairs (0.27 m treads) with a step-to gait: the feet close before
    the first riser, then the left foot steps a tread onto each stair and the right one joins
    it, and two short steps on the landing. Written from the format v1 reference alone, as a
    newcomer would: only v1's gait attributes, the planner shapes the rest. The same walk passes
    on 0.30 m treads (9.0 mm) and up to 10 cm stairs (nc_stairs_up_step_to_10cm); before the
    plan had the lifting foot unloaded through its heel's rise between levels
    (zmp_transfer_early), 6-8 cm stairs or 0.30 m treads planned but met 1.002-1.056 x
    l_hip_pitch in the run.</description>
  <terrain>
    <stairs x="0.60" count="4" rise="0.05" tread="0.27" width="1.6"/>
    <box pos="2.28 0 0.10" size="0.6 0.8 0.10"/>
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
