<?xml version="1.0"?>
<!-- Passes the null motor's zero power on as zero thrust: no force, no torque. -->
<direct name="ftc_null_thruster">
</direct>
