<scenario name="course_mixed" duration="60" version="1" expect="pass">
  <description>One walk over a 5 deg ramp (0.8 m, up 0.07 m) onto a 0.6 m platform, up four
    6 cm stairs of 0.30 m tread a tread at a time, and a 60 deg left curve on the landing at
    0.31 m, every landing's height and pitch from the terrain under it (terrain="follow").
    Only format v1's gait attributes: the planner shapes one gait for the whole walk (toe-off,
    the ZMP point, the COM rise onto each tread, the swing's vertical lift, the pelvis lean on
    the ramp and between treads, the toes' clearance from the risers). The COM plane at
    0.7435 m is the value the hand-tuned gait used; the shaping starts from it. 0.74 also
    walks (5.4 mm); the home posture's COM does not (the ZMP stops on the ramp's top edge,
    and the hip pitch reaches 1.10 x nominal on the stairs).
    The 0.09 m ramp steps keep the feet off the stairs' nosings (0.085 or 0.095 m put them
    where the nosings catch them).</description>
  <terrain>
    <ramp x="0.6" length="0.8" width="1.6" angle_deg="5"/>
    <box pos="1.7 0 0.035" size="0.3 0.8 0.035"/>
    <stairs x="2.0" z="0.07" count="4" rise="0.06" tread="0.30" width="1.6"/>
    <box pos="3.8 0 0.155" size="0.6 1.0 0.155"/>
  </terrain>
  <gait step_time="1.2" double_support="0.2" com_height="0.7435" swing_height="0.05"/>
  <walk terrain="follow">
    <step lx="0.09" ly="0.18" repeat="20"/>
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
    <step lx="0.08" ly="0.18" yaw_deg="10" repeat="6"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict"
            max_torque_ratio="1.0" max_final_error="0.10"/>
  <video camera="follow"/>
</scenario>
