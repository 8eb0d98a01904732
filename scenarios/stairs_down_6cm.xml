<scenario name="stairs_down_6cm" duration="34" version="1" expect="pass">
  <description>Down four 6 cm stairs (0.30 m treads) from the 0.24 m landing it starts on to the
    floor, walking backwards: the time reverse of stairs_up_6cm, on the same footholds in
    reverse order (the right foot steps back and down onto each tread first, 0.265 m behind
    the left; the left follows to 0.035 m behind it). Facing down the stairs Rh-1 cannot descend them: a
    stance hip low enough for the 0.58 m lead leg to reach 6 cm down sits behind its own ankle
    at the ankle's -25 deg (README, stairs). Played backwards, the climb's joint path keeps
    its ranges and speeds. Only format v1's gait is written: the planner chooses the
    toe-first landing (the toe-off in reverse time) and the rest (rh1bench plan prints it).</description>
  <terrain>
    <stairs x="-1.195" count="4" rise="0.06" tread="0.30" width="1.6"/>
    <box pos="0.605 0 0.12" size="0.6 0.8 0.12"/>
  </terrain>
  <gait step_time="1.2" double_support="0.2" com_height="0.74" swing_height="0.05"/>
  <walk terrain="follow">
    <step lx="-0.1" ly="0.18" repeat="2"/>
    <step lx="-0.035" ly="0.18"/>
    <step lx="-0.265" ly="0.18"/>
    <step lx="-0.035" ly="0.18"/>
    <step lx="-0.265" ly="0.18"/>
    <step lx="-0.035" ly="0.18"/>
    <step lx="-0.265" ly="0.18"/>
    <step lx="-0.035" ly="0.18"/>
    <step lx="-0.265" ly="0.18"/>
    <step lx="0" ly="0.18"/>
    <step lx="-0.02" ly="0.18"/>
    <step lx="-0.1" ly="0.18" repeat="4"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict"
            max_torque_ratio="1.0" max_final_error="0.10"/>
  <video camera="side"/>
</scenario>
