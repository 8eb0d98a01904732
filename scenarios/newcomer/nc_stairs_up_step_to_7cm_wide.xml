<scenario name="nc_stairs_up_step_to_7cm_wide" duration="30" version="1" expect="pass">
  <description>Up three 7 cm stairs of 0.28 m tread with a step-to gait at 1.3 s steps: the
    feet close before the first riser, the left foot steps a tread onto each stair and the
    right one joins it, then two short steps on the landing. Written from the format v1
    reference alone, as a newcomer would: only v1's gait attributes; the planner shapes the
    rest. Every search leaves a foot out of reach (each lead foot lands 0.28 m ahead of the
    other, the COM still over the trailing one): it walks because the shaping then lowers the
    COM around the double support of the three long steps (COM dips, 7-16 mm; `rh1bench plan`
    prints them, docs/scenario-format.md), at the cost of about 300 plans of planning.</description>
  <terrain>
    <stairs x="0.60" count="3" rise="0.07" tread="0.28" width="1.6"/>
    <box pos="2.04 0 0.105" size="0.6 0.8 0.105"/>
  </terrain>
  <gait step_time="1.3" double_support="0.25" swing_height="0.05"/>
  <walk terrain="follow">
    <step lx="0.1" ly="0.18" repeat="4"/>
    <step lx="0.03" ly="0.18"/>
    <step lx="0" ly="0.18"/>
    <step lx="0.28" ly="0.18"/>
    <step lx="0" ly="0.18"/>
    <step lx="0.28" ly="0.18"/>
    <step lx="0" ly="0.18"/>
    <step lx="0.28" ly="0.18"/>
    <step lx="0" ly="0.18"/>
    <step lx="0.1" ly="0.18" repeat="2"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
  <video camera="side"/>
</scenario>
