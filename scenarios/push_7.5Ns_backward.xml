<scenario name="push_7.5Ns_backward" duration="14" version="1" expect="pass">
  <description>push_lateral's walk with a 75 N shove on the torso for 0.1 s (7.5 N s) from the
    front, at mid single support: the strongest backward push on this walk that passes (issue
    13 asks for 10 N s: expected_fail/push_10Ns_backward, which no longer falls but keeps no ZMP
    margin in the double support after its landing). The stepping moves the landing back and
    keeps it there, the flying foot placed in the world (docs/control-tick.md, "Pushed
    backwards"). Its neighbours, measured with rh1bench run on copies: 7.0 N s 8.4 mm, 8.0 N s
    2.6 mm (fails), 7.5 N s at 4.25 s 4.5 mm (fails) and at 4.35 s 8.6 mm.</description>
  <gait step_time="0.8" double_support="0.1" swing_height="0.025"/>
  <walk>
    <step lx="0.05" ly="0.18"/>
    <step lx="0.10" ly="0.18" repeat="10"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <events>
    <push at="4.30" body="torso" force="-75 0 0" duration="0.1"/>
  </events>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict"
            max_torque_ratio="1.0" max_final_error="0.10"/>
  <video camera="side"/>
</scenario>
