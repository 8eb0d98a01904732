<scenario name="stairs_up_25cm" duration="28" version="1" expect="fail" expect_reason="joint_limits">
  <description>Four 25 cm stairs (0.30 m treads), climbed one tread at a time (lead foot up,
    trailing foot beside it), landings from the terrain: far more rise than 0.30 + 0.28 m legs
    with +-25 deg ankles can take. The plan check must refuse it before any physics, naming
    the step and the joint.</description>
  <terrain>
    <stairs x="0.6" count="4" rise="0.25" tread="0.30" width="1.6"/>
    <box pos="2.4 0 0.5" size="0.6 0.8 0.5"/>
  </terrain>
  <gait step_time="1.0" double_support="0.2" toe_off_deg="20" toe_off_lead="0.2"
        zmp_offset_x="-0.07" swing_height="0.03" com_height="0.74"/>
  <walk terrain="follow">
    <step lx="0.1" ly="0.18" repeat="4"/>
    <step lx="0.045" ly="0.18"/>
    <step lx="0" ly="0.18"/>
    <step lx="0.22" ly="0.18"/>
    <step lx="0.08" ly="0.18"/>
    <step lx="0.22" ly="0.18"/>
    <step lx="0.08" ly="0.18"/>
    <step lx="0.22" ly="0.18"/>
    <step lx="0.08" ly="0.18"/>
    <step lx="0.22" ly="0.18"/>
    <step lx="0.08" ly="0.18"/>
    <step lx="0.1" ly="0.18"/>
    <step lx="0" ly="0.18"/>
  </walk>
</scenario>
