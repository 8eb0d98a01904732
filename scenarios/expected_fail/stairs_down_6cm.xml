<scenario name="stairs_down_6cm" duration="34" version="1" expect="fail" expect_reason="joint_limits">
  <description>Down four 6 cm stairs (0.30 m treads) from a 0.24 m platform, a tread at a time:
    the lead foot 0.195 m ahead (the rear toe 4 cm over the nosing, the lead heel 1.5 cm past
    the riser below), with stairs_up_6cm's gait. Rh-1 cannot: with the stance foot flat, a
    stance hip low enough for a 0.58 m lead leg to reach 6 cm down sits behind its own ankle at
    the ankle's -25 deg (README, stairs). The plan check refuses it: on the first step down the
    lead knee passes its speed limit as the leg runs out of reach and the stance ankle passes
    -25 deg; later steps ask -44 deg of it. Kept here as the measured edge of the envelope.</description>
  <terrain>
    <box pos="-0.4 0 0.12" size="1.0 0.8 0.12"/>
    <stairs x="0.6" z="0.24" count="3" rise="-0.06" tread="0.30" width="1.6"/>
  </terrain>
  <gait step_time="1.2" double_support="0.2" com_height="0.74" com_height_lag="0.15"
        toe_off_deg="25" toe_off_peak="0.3" toe_off_end="0.95" toe_off_lead="0.1"
        zmp_offset_x="-0.04" swing_height="0.05"/>
  <walk terrain="follow">
    <step lx="0.1" ly="0.18" repeat="4"/>
    <step lx="0.085" ly="0.18"/>
    <step lx="0" ly="0.18"/>
    <step lx="0.195" ly="0.18"/>
    <step lx="0.105" ly="0.18"/>
    <step lx="0.195" ly="0.18"/>
    <step lx="0.105" ly="0.18"/>
    <step lx="0.195" ly="0.18"/>
    <step lx="0.105" ly="0.18"/>
    <step lx="0.195" ly="0.18"/>
    <step lx="0.105" ly="0.18"/>
    <step lx="0.1" ly="0.18"/>
    <step lx="0" ly="0.18"/>
  </walk>
</scenario>
