<scenario name="stairs_down_10cm" duration="34" version="1" expect="pass">
  <description>Down four 10 cm stairs (0.30 m treads) from the 0.4 m landing to the
    floor, walking backwards like stairs_down_6cm: stairs_up_10cm's footholds in reverse
    order, with the toe-off in reverse (toe_off_reversed) and each swing onto a lower tread
    moving over first and coming down alone for its last 14 % (swing_vertical), the reverse
    of the climb's lift. The preview control is not time-symmetric (the COM leads the ZMP
    reference in either direction of time), so the climb's own gait fits only narrowly here:
    at its 7 deg lean and 6.5 cm ZMP point the stance ankle needs -25.5 deg at the first step
    down, and a 6 deg lean with 7 cm fits with 0.08 deg to spare. This gait came from a local
    random search of the plan around that fit (240 drafts, 36 fit; the four best all pass in
    closed loop): 5.5 deg of lean, the ZMP point 7.3 cm back, the COM plane at 0.753 m,
    1.25 s steps, feet 0.171 m apart. Its plan keeps the stance ankle 1.5 deg inside -25
    deg; the stairs may sit 1 cm nearer or further.</description>
  <terrain>
    <stairs x="-1.195" count="4" rise="0.10" tread="0.30" width="1.6"/>
    <box pos="0.605 0 0.2" size="0.6 0.8 0.2"/>
  </terrain>
  <gait shaping="off" step_time="1.25" double_support="0.2" com_height="0.753" com_height_lag="0.3"
        toe_off_deg="26.6" toe_off_peak="0.34" toe_off_end="0.94" toe_off_lead="0.11"
        toe_off_reversed="on" zmp_offset_x="-0.073" swing_height="0.028" swing_vertical="0.14"
        torso_lean_stairs_deg="5.5"/>
  <walk terrain="follow" riser_clearance="0.025">
    <step lx="-0.1" ly="0.171" repeat="2"/>
    <step lx="-0.035" ly="0.171"/>
    <step lx="-0.265" ly="0.171"/>
    <step lx="-0.035" ly="0.171"/>
    <step lx="-0.265" ly="0.171"/>
    <step lx="-0.035" ly="0.171"/>
    <step lx="-0.265" ly="0.171"/>
    <step lx="-0.035" ly="0.171"/>
    <step lx="-0.265" ly="0.171"/>
    <step lx="0" ly="0.171"/>
    <step lx="-0.02" ly="0.171"/>
    <step lx="-0.1" ly="0.171" repeat="4"/>
    <step lx="0" ly="0.171"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict"
            max_torque_ratio="1.0" max_final_error="0.10"/>
</scenario>
