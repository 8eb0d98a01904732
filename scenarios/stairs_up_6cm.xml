<scenario name="stairs_up_6cm" duration="34" version="1" expect="pass">
  <description>Four stairs of 6 cm rise and 0.30 m tread, then the landing at 0.24 m, climbed a
    tread at a time: the left foot leads 0.265 m onto each tread (its heel 2 cm past the
    nosing), the right follows 0.035 m ahead of it (its toe 2.5 cm short of the next riser);
    a 0.22 m sole leaves no room for shorter leads on a 0.30 m tread. Every landing's height
    comes from the terrain under it (terrain="follow"). Slow steps (1.2 s) with the ZMP point
    7 cm behind the sole centre and a 25 deg toe-off kept flat-footed late into the swing keep
    the stance and swing ankles inside their -25 deg; the heel rises 0.1 s before lift-off;
    the COM plane's rise onto each tread starts 0.15 s after the centred timing
    (com_height_lag), so the trailing leg is not asked to reach down from a raised hip.
    Landings keep their toe 2.5 cm short of a riser (riser_clearance), and each swing onto a
    higher tread rises alone for its first 8 % (swing_vertical): moving as it rose, the toe
    met the riser 8-13 mm deep in the plan and stubbed it in the run. The pelvis leans 5 deg
    forward while the feet stand on two treads (torso_lean_stairs_deg), which gives the
    trailing ankle back what the later swing takes from it.</description>
  <terrain>
    <stairs x="0.6" count="4" rise="0.06" tread="0.30" width="1.6"/>
    <box pos="2.4 0 0.12" size="0.6 0.8 0.12"/>
  </terrain>
  <gait shaping="off" step_time="1.2" double_support="0.2" com_height="0.74" com_height_lag="0.15"
        toe_off_deg="25" toe_off_peak="0.3" toe_off_end="0.95" toe_off_lead="0.1"
        zmp_offset_x="-0.07" swing_height="0.05" swing_vertical="0.08" torso_lean_stairs_deg="5"/>
  <walk terrain="follow" riser_clearance="0.025">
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
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict"
            max_torque_ratio="1.0" max_final_error="0.10"/>
  <video camera="side"/>
</scenario>
