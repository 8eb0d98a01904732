<scenario name="ramp_down_5deg" duration="34" version="1" expect="pass">
  <description>From a 0.14 m platform down a 5 deg ramp (1.6 m) and on along the floor, every
    landing's drop and pitch taken from the terrain under it (terrain="follow"), the steps
    not yet started fitted again at each landing to where the feet really are.</description>
  <terrain>
    <box pos="-0.6 0 0.07" size="1.2 0.8 0.07"/>
    <ramp x="0.6" z="0.14" length="1.6" width="1.6" angle_deg="-5"/>
  </terrain>
  <gait step_time="0.8" double_support="0.1" swing_height="0.025" preview="1.6"/>
  <walk terrain="follow">
    <step lx="0.04" ly="0.18"/>
    <step lx="0.09" ly="0.18" repeat="30"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict"
            max_torque_ratio="1.0" max_final_error="0.10"/>
  <video camera="side"/>
</scenario>
