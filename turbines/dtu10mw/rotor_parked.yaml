# DTU 10 MW rotor parked: the same rotor, drivetrain and air as rotor_land.yaml, blades feathered to
# 90 deg and the rotor idling (no generator torque, no brake) - OpenFAST's parked/idling state, as
# turbines/nrel5mw/rotor_parked.yaml. Used by cases/heave_plate_study/ (the parked condition).
# The BEM as the operating rotor's, tangential induction included. a' is relative to the blade's
# in-plane speed (Omega r plus the wind's in-plane part), which passes through zero on a rotor that
# barely turns; there the BEM equations admit spurious high-swirl roots (on this blade, feathered at
# 10 m/s, relative speeds of 60-400 m/s at mid-span for |Vy| < 0.1 m/s). Until session 6 this rotor
# ran without a' for that reason (AeroDyn TanInd False). The BEM solve now holds a and a' to
# AeroDyn's limits and, in nearly axial inflow, takes the root nearest the undisturbed angle
# (aero/README.md, BemElement.ParkedRotorContinuousThroughZeroInPlaneSpeed), so the element is
# continuous through Vy = 0 with a' on.
blade: DTU_10MW_AeroDyn15_blade.dat
airfoils: [Airfoils/Cylinder_AeroDyn15.dat, Airfoils/FFA_W3_600_AeroDyn15.dat, Airfoils/FFA_W3_480_AeroDyn15.dat,
           Airfoils/FFA_W3_360_AeroDyn15.dat, Airfoils/FFA_W3_301_AeroDyn15.dat, Airfoils/FFA_W3_241_AeroDyn15.dat]
air_density: 1.225
bem: {tip_loss: true, hub_loss: true, tangential_induction: true, drag_in_axial: true, drag_in_tangential: true,
      skew_correction: true}
drivetrain: {gearbox_ratio: 50, generator_inertia: 1500.5, generator_efficiency: 0.94}
controller: {type: parked, pitch_deg: 90}
