<?xml version="1.0"?>
<!-- Project dialect of the PIDFTPPC HIL set-up: common.xml plus two messages.
     Ids 52500-52501: a range no dialect shipped with pymavlink 2.4.50 uses
     (csAirLink ends at 52001, storm32 starts at 60000).
     C headers and the Python module are generated from this file at build time
     (px4_module/mavlink/generate.py); common.xml comes from the installed pymavlink. -->
<mavlink>
  <include>common.xml</include>
  <version>3</version>
  <dialect>52</dialect>
  <messages>
    <message id="52500" name="FTPPC_REFERENCE">
      <description>Harness to autopilot, once per simulation step, sent before that step's HIL_SENSOR: the attitude reference in wind axes and the airspeed the throttle holds. The autopilot uses the latest one it has received, each value clamped to the set-point range of the core (control_stack.hpp, Setpoint; a NaN counts as 0).</description>
      <field type="uint64_t" name="time_usec" units="us">Simulation time of the step this reference belongs to.</field>
      <field type="float" name="mu_rad" units="rad">Bank angle about the velocity vector.</field>
      <field type="float" name="alpha_rad" units="rad">Angle of attack.</field>
      <field type="float" name="beta_rad" units="rad">Sideslip angle.</field>
      <field type="float" name="airspeed_mps" units="m/s">True airspeed for the throttle's airspeed hold; 0: no airspeed hold.</field>
    </message>
    <message id="52501" name="FTPPC_STATUS">
      <description>Autopilot to harness, once per control step, sent just before that step's HIL_ACTUATOR_CONTROLS: the controller's internal state for logs and the judge. Angles in the order (mu, alpha, beta); surfaces in the order (aileron, elevator, rudder).</description>
      <field type="uint64_t" name="time_usec" units="us">HIL_SENSOR.time_usec of the step.</field>
      <field type="float" name="bound_time_s" units="s">Time since engage: the prescribed bounds' clock.</field>
      <field type="float[3]" name="x1_rad" units="rad">Measured mu, alpha, beta.</field>
      <field type="float[3]" name="x1d_rad" units="rad">Shaped reference.</field>
      <field type="float[3]" name="error_rad" units="rad">Tracking error x1 - x1d.</field>
      <field type="float[3]" name="bound_lower_rad" units="rad">Lower prescribed bound -kl eps(t) (negative).</field>
      <field type="float[3]" name="bound_upper_rad" units="rad">Upper prescribed bound ku eps(t).</field>
      <field type="float[3]" name="s">Transformed error.</field>
      <field type="float[3]" name="e">PID-type filtered error.</field>
      <field type="float[3]" name="d_hat">Disturbance-observer output.</field>
      <field type="float[3]" name="nn_out">RBF network output W^T phi.</field>
      <field type="float" name="w_norm">Frobenius norm of the network weights.</field>
      <field type="float[3]" name="u_cmd_rad" units="rad">Surface commands after saturation, before the fault stage.</field>
      <field type="float[3]" name="u_applied_rad" units="rad">Surface deflections after the fault stage (what HIL_ACTUATOR_CONTROLS carries, in rad).</field>
      <field type="float" name="throttle">Throttle command, 0..1.</field>
      <field type="uint8_t" name="controller">Controller in use: the core's ControllerType value (0 pidftppc, 1 pidftppc_literal, 2 bsc, 3 bsc_soft, 4 cascade).</field>
      <field type="uint8_t" name="bound_reached">Bit i set: the transform clamp of angle i (0 mu, 1 alpha, 2 beta) is active this step.</field>
      <field type="uint8_t" name="saturated">Bit i set: surface i (0 aileron, 1 elevator, 2 rudder) is at its limit.</field>
      <field type="uint8_t" name="faulted">Bit i set: a fault other than OK is injected on surface i.</field>
    </message>
  </messages>
</mavlink>
