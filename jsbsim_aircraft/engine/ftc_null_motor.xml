<?xml version="1.0"?>
<!-- A motor of zero power. It exists only so that JSBSim's FCS carries throttle channels
     (fcs/throttle-cmd-norm, fcs/throttle-pos-norm) that JSBSim's own trimmer can move. The
     propeller thrust is the external force in ftc_aerosonde.xml (docs/airframe.md). -->
<electric_engine name="ftc_null_motor">
  <power unit="WATTS"> 0 </power>
</electric_engine>
