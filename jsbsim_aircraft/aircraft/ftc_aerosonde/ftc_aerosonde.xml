<?xml version="1.0"?>
<!--
  ftc_aerosonde: the PIDFTPPC paper's model form (its eq. 5 linear-coefficient aerodynamics)
  with the public Aerosonde numbers of Beard & McLain, "Small Unmanned Aircraft" (1st ed.).
  It is NOT the paper's own aircraft (the paper's reference [35] could not be found).
  Numbers: docs/airframe.md, mirrored in harness/ftc_hil/plant/airframe.py;
  tests/test_plant_conformance.py checks this file against those numbers.

  All reference points (CG, AERORP, EYEPOINT, VRP) coincide, so aerodynamic moments are
  about the CG and the moment functions below are exactly eq. 5.
  Sign convention (the paper's, Beard & McLain's): positive elevator = trailing edge down
  (nose-down moment, Cmde < 0); positive aileron = right aileron up / left down (roll right,
  Clda > 0); positive rudder = trailing edge left (yaw left, Cndr < 0).
  Commands fcs/*-cmd-norm in [-1, 1] map to +-25 deg; positions fcs/*-pos-rad are radians.
  Engine files (zero-power motor for the trimmer's throttle): ../../engine/ftc_null_*.xml.
-->
<fdm_config name="ftc_aerosonde" version="2.0" release="ALPHA">

  <fileheader>
    <author>ftppc project</author>
    <description>Paper eq. 5 model form with public Aerosonde numbers; propeller model T = 0.5 rho S_prop C_prop ((k_motor dt)^2 - V^2)</description>
  </fileheader>

  <metrics>
    <wingarea unit="M2"> 0.55 </wingarea>
    <wingspan unit="M"> 2.8956 </wingspan>
    <chord unit="M"> 0.18994 </chord>
    <htailarea unit="M2"> 0 </htailarea>
    <htailarm unit="M"> 0 </htailarm>
    <vtailarea unit="M2"> 0 </vtailarea>
    <vtailarm unit="M"> 0 </vtailarm>
    <location name="AERORP" unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
    <location name="EYEPOINT" unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
    <location name="VRP" unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
  </metrics>

  <!-- ixz is the plain product of inertia, integral of x z dm (Stevens & Lewis' Jxz);
       negated_crossproduct_inertia="false" tells JSBSim it is given that way.
       Given in SLUG*FT2, converted here with exact constants (1 kg m^2 = 0.737562149 slug ft^2),
       because JSBSim's own KG*M2 factor is 9e-5 off (it uses 1 slug ft^2 = 1.35594 kg m^2).
       In kg m^2: Jx 0.8244, Jy 1.135, Jz 1.759, Jxz 0.1204. -->
  <mass_balance negated_crossproduct_inertia="false">
    <ixx unit="SLUG*FT2"> 0.608046236 </ixx>
    <iyy unit="SLUG*FT2"> 0.837133039 </iyy>
    <izz unit="SLUG*FT2"> 1.297371820 </izz>
    <ixy unit="SLUG*FT2"> 0 </ixy>
    <ixz unit="SLUG*FT2"> 0.088802483 </ixz>
    <iyz unit="SLUG*FT2"> 0 </iyz>
    <emptywt unit="KG"> 13.5 </emptywt>
    <location name="CG" unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
  </mass_balance>

  <!-- A zero-power motor with a direct thruster: no force, no torque. It only gives JSBSim's FCS the
       throttle channel its trimmer (simulation/do_simple_trim) moves; the thrust is the external
       force below, which reads fcs/throttle-pos-norm. -->
  <propulsion>
    <engine file="ftc_null_motor">
      <thruster file="ftc_null_thruster">
        <location unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
        <orient unit="DEG"> <roll> 0 </roll> <pitch> 0 </pitch> <yaw> 0 </yaw> </orient>
      </thruster>
    </engine>
  </propulsion>

  <!-- In the air only; JSBSim requires the element. -->
  <ground_reactions/>

  <flight_control name="ftc_aerosonde">
    <!-- Plant-side fault points, eq. 13: u = rho u0 + b (rho clamped to 0..1). -->
    <property value="1"> fcs/aileron-effectiveness </property>
    <property value="1"> fcs/elevator-effectiveness </property>
    <property value="1"> fcs/rudder-effectiveness </property>
    <property value="0"> fcs/aileron-bias-rad </property>
    <property value="0"> fcs/elevator-bias-rad </property>
    <property value="0"> fcs/rudder-bias-rad </property>

    <channel name="Roll">
      <pure_gain name="fcs/aileron-cmd-rad">
        <description>u0: commanded aileron, 1 norm = 25 deg</description>
        <input> fcs/aileron-cmd-norm </input>
        <gain> 0.4363323129985824 </gain>
        <clipto> <min> -0.4363323129985824 </min> <max> 0.4363323129985824 </max> </clipto>
      </pure_gain>
      <fcs_function name="fcs/aileron-faulted-rad">
        <description>u = rho u0 + b</description>
        <function>
          <sum>
            <product>
              <max> <value> 0 </value> <min> <value> 1 </value> <property> fcs/aileron-effectiveness </property> </min> </max>
              <property> fcs/aileron-cmd-rad </property>
            </product>
            <property> fcs/aileron-bias-rad </property>
          </sum>
        </function>
      </fcs_function>
      <!-- Ideal actuator (the paper's); it carries JSBSim's fail_zero / fail_stuck / fail_hardover. -->
      <actuator name="fcs/aileron-actuator">
        <input> fcs/aileron-faulted-rad </input>
        <clipto> <min> -0.4363323129985824 </min> <max> 0.4363323129985824 </max> </clipto>
        <output> fcs/aileron-pos-rad </output>
      </actuator>
    </channel>

    <channel name="Pitch">
      <!-- JSBSim's trimmer moves the elevator through fcs/pitch-trim-cmd-norm; the harness folds
           the trimmed value back into fcs/elevator-cmd-norm and keeps pitch trim at 0. -->
      <summer name="fcs/elevator-cmd-sum-norm">
        <input> fcs/elevator-cmd-norm </input>
        <input> fcs/pitch-trim-cmd-norm </input>
      </summer>
      <pure_gain name="fcs/elevator-cmd-rad">
        <description>u0: commanded elevator, 1 norm = 25 deg</description>
        <input> fcs/elevator-cmd-sum-norm </input>
        <gain> 0.4363323129985824 </gain>
        <clipto> <min> -0.4363323129985824 </min> <max> 0.4363323129985824 </max> </clipto>
      </pure_gain>
      <fcs_function name="fcs/elevator-faulted-rad">
        <description>u = rho u0 + b</description>
        <function>
          <sum>
            <product>
              <max> <value> 0 </value> <min> <value> 1 </value> <property> fcs/elevator-effectiveness </property> </min> </max>
              <property> fcs/elevator-cmd-rad </property>
            </product>
            <property> fcs/elevator-bias-rad </property>
          </sum>
        </function>
      </fcs_function>
      <actuator name="fcs/elevator-actuator">
        <input> fcs/elevator-faulted-rad </input>
        <clipto> <min> -0.4363323129985824 </min> <max> 0.4363323129985824 </max> </clipto>
        <output> fcs/elevator-pos-rad </output>
      </actuator>
    </channel>

    <channel name="Yaw">
      <pure_gain name="fcs/rudder-cmd-rad">
        <description>u0: commanded rudder, 1 norm = 25 deg</description>
        <input> fcs/rudder-cmd-norm </input>
        <gain> 0.4363323129985824 </gain>
        <clipto> <min> -0.4363323129985824 </min> <max> 0.4363323129985824 </max> </clipto>
      </pure_gain>
      <fcs_function name="fcs/rudder-faulted-rad">
        <description>u = rho u0 + b</description>
        <function>
          <sum>
            <product>
              <max> <value> 0 </value> <min> <value> 1 </value> <property> fcs/rudder-effectiveness </property> </min> </max>
              <property> fcs/rudder-cmd-rad </property>
            </product>
            <property> fcs/rudder-bias-rad </property>
          </sum>
        </function>
      </fcs_function>
      <actuator name="fcs/rudder-actuator">
        <input> fcs/rudder-faulted-rad </input>
        <clipto> <min> -0.4363323129985824 </min> <max> 0.4363323129985824 </max> </clipto>
        <output> fcs/rudder-pos-rad </output>
      </actuator>
    </channel>

    <channel name="Throttle">
      <!-- JSBSim copies fcs/throttle-cmd-norm to fcs/throttle-pos-norm; this clips it to 0..1. -->
      <pure_gain name="fcs/throttle-clip">
        <input> fcs/throttle-cmd-norm </input>
        <gain> 1 </gain>
        <clipto> <min> 0 </min> <max> 1 </max> </clipto>
        <output> fcs/throttle-pos-norm </output>
      </pure_gain>
    </channel>
  </flight_control>

  <external_reactions>
    <!-- Propeller (Beard & McLain 1st ed.): T = 0.5 rho S_prop C_prop ((k_motor dt)^2 - V^2),
         S_prop = 0.2027 m^2 = 2.181843 ft^2, C_prop = 1, k_motor = 80 m/s = 262.467192 ft/s.
         In slug-ft-s the product is in lbf. Along body x, through the CG (no moment). -->
    <force name="propeller" frame="BODY" unit="LBS">
      <function name="propulsion/thrust-lbs">
        <product>
          <value> 0.5 </value>
          <property> atmosphere/rho-slugs_ft3 </property>
          <value> 2.181843 </value>
          <value> 1.0 </value>
          <difference>
            <pow> <product> <value> 262.467192 </value> <property> fcs/throttle-pos-norm </property> </product> <value> 2 </value> </pow>
            <pow> <property> velocities/vt-fps </property> <value> 2 </value> </pow>
          </difference>
        </product>
      </function>
      <location unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
      <direction> <x> 1 </x> <y> 0 </y> <z> 0 </z> </direction>
    </force>
  </external_reactions>

  <aerodynamics>
    <!-- Eq. 5 coefficients (docs/airframe.md). Angles in rad; p, r scaled by b/(2V), q by c/(2V). -->
    <property value="0.28"> aero/coeff/CL0 </property>
    <property value="3.45"> aero/coeff/CLa </property>
    <property value="0.04552"> aero/coeff/CD0 </property>
    <property value="0.04482"> aero/coeff/CDa </property>
    <property value="0.27614"> aero/coeff/CDa2 </property>
    <property value="0"> aero/coeff/CY0 </property>
    <property value="-0.98"> aero/coeff/CYb </property>
    <property value="0"> aero/coeff/Cl0 </property>
    <property value="-0.12"> aero/coeff/Clb </property>
    <property value="-0.26"> aero/coeff/Clp </property>
    <property value="0.14"> aero/coeff/Clr </property>
    <property value="0.08"> aero/coeff/Clda </property>
    <property value="0.105"> aero/coeff/Cldr </property>
    <property value="-0.02338"> aero/coeff/Cm0 </property>
    <property value="-0.38"> aero/coeff/Cma </property>
    <property value="-3.6"> aero/coeff/Cmq </property>
    <property value="-0.5"> aero/coeff/Cmde </property>
    <property value="0"> aero/coeff/Cn0 </property>
    <property value="0.25"> aero/coeff/Cnb </property>
    <property value="0.022"> aero/coeff/Cnp </property>
    <property value="-0.35"> aero/coeff/Cnr </property>
    <property value="0.06"> aero/coeff/Cnda </property>
    <property value="-0.032"> aero/coeff/Cndr </property>

    <!-- Wind axes: JSBSim negates DRAG and LIFT itself; SIDE is along the wind y axis. -->
    <axis name="LIFT">
      <function name="aero/force/L-lbs">
        <description>L = qbar S (CL0 + CLa alpha)</description>
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <sum>
            <property> aero/coeff/CL0 </property>
            <product> <property> aero/coeff/CLa </property> <property> aero/alpha-rad </property> </product>
          </sum>
        </product>
      </function>
    </axis>

    <axis name="DRAG">
      <function name="aero/force/D-lbs">
        <description>D = qbar S (CD0 + CDa alpha + CDa2 alpha^2)</description>
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <sum>
            <property> aero/coeff/CD0 </property>
            <product> <property> aero/coeff/CDa </property> <property> aero/alpha-rad </property> </product>
            <product> <property> aero/coeff/CDa2 </property> <property> aero/alpha-rad </property> <property> aero/alpha-rad </property> </product>
          </sum>
        </product>
      </function>
    </axis>

    <axis name="SIDE">
      <function name="aero/force/Y-lbs">
        <description>Y = qbar S (CY0 + CYb beta)</description>
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <sum>
            <property> aero/coeff/CY0 </property>
            <product> <property> aero/coeff/CYb </property> <property> aero/beta-rad </property> </product>
          </sum>
        </product>
      </function>
    </axis>

    <axis name="ROLL">
      <function name="aero/moment/Lroll-lbsft">
        <description>L = qbar S b (Cl0 + Clb beta + Clda da + Cldr dr + Clp b p/(2V) + Clr b r/(2V))</description>
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <property> metrics/bw-ft </property>
          <sum>
            <property> aero/coeff/Cl0 </property>
            <product> <property> aero/coeff/Clb </property> <property> aero/beta-rad </property> </product>
            <product> <property> aero/coeff/Clda </property> <property> fcs/aileron-pos-rad </property> </product>
            <product> <property> aero/coeff/Cldr </property> <property> fcs/rudder-pos-rad </property> </product>
            <product> <property> aero/coeff/Clp </property> <property> aero/bi2vel </property> <property> velocities/p-aero-rad_sec </property> </product>
            <product> <property> aero/coeff/Clr </property> <property> aero/bi2vel </property> <property> velocities/r-aero-rad_sec </property> </product>
          </sum>
        </product>
      </function>
    </axis>

    <axis name="PITCH">
      <function name="aero/moment/M-lbsft">
        <description>M = qbar S c (Cm0 + Cma alpha + Cmde de + Cmq c q/(2V))</description>
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <property> metrics/cbarw-ft </property>
          <sum>
            <property> aero/coeff/Cm0 </property>
            <product> <property> aero/coeff/Cma </property> <property> aero/alpha-rad </property> </product>
            <product> <property> aero/coeff/Cmde </property> <property> fcs/elevator-pos-rad </property> </product>
            <product> <property> aero/coeff/Cmq </property> <property> aero/ci2vel </property> <property> velocities/q-aero-rad_sec </property> </product>
          </sum>
        </product>
      </function>
    </axis>

    <axis name="YAW">
      <function name="aero/moment/N-lbsft">
        <description>N = qbar S b (Cn0 + Cnb beta + Cnda da + Cndr dr + Cnp b p/(2V) + Cnr b r/(2V))</description>
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <property> metrics/bw-ft </property>
          <sum>
            <property> aero/coeff/Cn0 </property>
            <product> <property> aero/coeff/Cnb </property> <property> aero/beta-rad </property> </product>
            <product> <property> aero/coeff/Cnda </property> <property> fcs/aileron-pos-rad </property> </product>
            <product> <property> aero/coeff/Cndr </property> <property> fcs/rudder-pos-rad </property> </product>
            <product> <property> aero/coeff/Cnp </property> <property> aero/bi2vel </property> <property> velocities/p-aero-rad_sec </property> </product>
            <product> <property> aero/coeff/Cnr </property> <property> aero/bi2vel </property> <property> velocities/r-aero-rad_sec </property> </product>
          </sum>
        </product>
      </function>
    </axis>
  </aerodynamics>
</fdm_config>
