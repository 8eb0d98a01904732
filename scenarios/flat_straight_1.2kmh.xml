<scenario name="flat_straight_1.2kmh" duration="26" version="1" expect="pass">
  <description>42 steps straight ahead on flat ground at 1.2 km/h, beyond the paper's
    1 km/h in simulation: 0.18 m steps every 0.5 s (80 ms double support), a half step to
    start and one to stop. Only format v1's gait is written: the planner shapes the toe-off
    (on a swing this quick it turns and levels out sooner), the heel lead and the ZMP point.
    Faster at this cadence: 0.185 m steps still pass (1.28 km/h, knee speed at 1.00 x its
    limit); at 0.19 m the trailing ankle passes -25 deg just after lift-off at step 3 and the
    plan is refused. At 0.45 s steps the swing's hip pitch needs more than its 44.8 N m
    nominal torque.</description>
  <gait step_time="0.5" double_support="0.08" swing_height="0.02" preview="1.6"/>
  <walk>
    <step lx="0.09" ly="0.18"/>
    <step lx="0.18" ly="0.18" repeat="40"/>
    <step lx="0.09" ly="0.18"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict"
            max_torque_ratio="1.0" max_final_error="0.10"/>
  <video camera="follow"/>
</scenario>
