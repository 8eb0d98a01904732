<scenario name="stand" duration="5" version="1" expect="pass">
  <description>Stand still for 5 s in the home posture (knees bent 40 deg): joint PD with a
    gravity feed-forward. The first rung of the ladder: everything else builds on it.</description>
  <criteria fall="forbid" min_zmp_margin="0.02" joint_limits="strict"
            max_torque_ratio="1.0" max_final_error="0.02"/>
  <video width="640" height="480" fps="30" camera="side"/>
</scenario>
