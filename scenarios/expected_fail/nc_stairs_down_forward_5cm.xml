<scenario name="nc_stairs_down_forward_5cm" duration="34" version="1" expect="fail" expect_reason="joint_limits">
  <description>Down four 5 cm stairs (0.30 m treads) facing forward, from a 0.20 m landing,
    with a step-to gait: the left foot steps down onto each tread (0.265 m ahead), the right
    one joins it (0.035 m ahead). Written from the format v1 reference alone, as a newcomer
    would: only v1's gait attributes, the planner shapes the rest (for a forward descent it
    lands each foot on its toe, raises the trailing heel in the double support, moves the
    stance foot's ZMP point 10 cm towards its toe and starts the COM a quarter of the rise
    lower). A finding about Rh-1's legs: it does not fit, so 6, 7 and 8 cm are not tried
    (stairs_down_6cm descends backwards instead). Shaped, the stance foot on the tread above,
    flat in single support (a raised heel there would leave the ZMP the toe's line), bends its
    ankle past -25 deg from t = 8.47 s, early in the first lead swing, and to -40.8 deg at
    t = 9.55 s in the double support after the landing, before its heel can rise far enough.
    Before these rules the shaping held the COM back over the stance heel and the lead foot
    ran 1.4 mm out of reach (0.5814 m of 0.5800 m) at t = 9.06 s. The step binds first: a
    0.265 m step from feet side by side is 2.7 mm out of reach even on level ground (0.5 cm
    steps), and 0.24 m, the shortest that puts a 0.22 m sole on the next tread with 1 cm to
    spare each side, is still at the leg's 0.5800 m. Lower stairs do not fit either: at 1.5,
    2 and 4 cm the stance ankle reaches -29, -31 and -38 deg, at 3 cm the lead ankle +35 deg
    (rh1bench plan, shaped). With the toe over each nosing (treads of 0.18-0.20 m, steps as
    long) 2-5 cm still break the stance ankle (-30 to -40 deg); docs/deviations.md has why.</description>
  <terrain>
    <box pos="0 0 0.1" size="0.6 0.8 0.1"/>
    <stairs x="0.60" z="0.20" count="4" rise="-0.05" tread="0.30" width="1.6"/>
  </terrain>
  <gait step_time="1.2" double_support="0.2" swing_height="0.04"/>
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
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
  <video camera="side"/>
</scenario>
