# DTU 10 MW rotor parked: the same rotor, drivetrain and air as rotor_land.yaml, blades feathered to
# 90 deg and the rotor idling (no generator torque, no brake) - OpenFAST's parked/idling state, as
# turbines/nrel5mw/rotor_parked.yaml. Used by cases/heave_plate_study/ (the parked condition).
# One change from the operating rotor: no tangential induction (AeroDyn TanInd False). a' is relative
# to the blade's in-plane speed (Omega r plus the wind's in-plane part), which passes through zero on
# a rotor that barely turns; there the BEM equations admit spurious high-swirl roots (on this blade,
# feathered at 10 m/s, relative speeds of 60-400 m/s at mid-span for |Vy| < 0.1 m/s) and the loads
# jump as Vy changes sign, which stops the integrator. Without a' the element is continuous through
# Vy = 0; a feathered rotor's swirl is negligible (a < 1e-3 there).
# Since session 6 the BEM solve holds a' to AeroDyn's limits and takes the root nearest the
# undisturbed angle in nearly axial inflow (aero/README.md), and this rotor also runs with
# tangential_induction: true (design3_parked.yaml, 120 s: rotor 0.02 rpm, thrust 4.8 kN); it stays
# off here so that the parked results in cases/heave_plate_study/README.md are the ones published.
blade: DTU_10MW_AeroDyn15_blade.dat
airfoils: [Airfoils/Cylinder_AeroDyn15.dat, Airfoils/FFA_W3_600_AeroDyn15.dat, Airfoils/FFA_W3_480_AeroDyn15.dat,
           Airfoils/FFA_W3_360_AeroDyn15.dat, Airfoils/FFA_W3_301_AeroDyn15.dat, Airfoils/FFA_W3_241_AeroDyn15.dat]
air_density: 1.225
bem: {tip_loss: true, hub_loss: true, tangential_induction: false, drag_in_axial: true, drag_in_tangential: true,
      skew_correction: true}
drivetrain: {gearbox_ratio: 50, generator_inertia: 1500.5, generator_efficiency: 0.94}
controller: {type: parked, pitch_deg: 90}
