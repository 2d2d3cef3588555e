# DTU 10 MW rotor, drivetrain and a land-based baseline controller: a `rotor:` section.
# Geometry (hub radius 2.8 m, tip radius 89.2 m, precone -2.5 deg, shaft tilt -5 deg, apex) comes from
# the tower section's `rna.elastodyn`; the rotor inertia about the shaft from its blades and hub.
# Sources (turbines/dtu10mw/README.md): AeroDyn v15 blade (40 nodes, prebend BlCrvAC to -3.33 m) and
# airfoil files and AeroDyn options of the OpenFAST model [B8]; gearbox 50:1 and generator inertia
# 1500.5 kg m^2 (HSS) from its ElastoDyn file; generator efficiency 94 % (Bak et al. 2013; DTU WE
# controller generatorEfficiency 0.94); controller preset `dtu10mw_land` (control/baseline_controller.cpp).
blade: DTU_10MW_AeroDyn15_blade.dat
# In the order of the AeroDyn main file's AFNames (BlAFID 1..6).
airfoils: [Airfoils/Cylinder_AeroDyn15.dat, Airfoils/FFA_W3_600_AeroDyn15.dat, Airfoils/FFA_W3_480_AeroDyn15.dat,
           Airfoils/FFA_W3_360_AeroDyn15.dat, Airfoils/FFA_W3_301_AeroDyn15.dat, Airfoils/FFA_W3_241_AeroDyn15.dat]
air_density: 1.225
# AeroDyn15 main file: TipLoss, HubLoss, TanInd, AIDrag, TIDrag all True; SkewMod 2 (Pitt/Peters).
bem: {tip_loss: true, hub_loss: true, tangential_induction: true, drag_in_axial: true, drag_in_tangential: true,
      skew_correction: true}
drivetrain: {gearbox_ratio: 50, generator_inertia: 1500.5, generator_efficiency: 0.94}
# The preset holds the 6 rpm minimum speed at 4-7 m/s and pitches there to the DTU WE controller's
# minimum-pitch table (wpdata.100 of the LIFES50+ model, data/dtu10mw/platform/nautilus10/
# .../Control/wpdata.100: the pitch of the most power at 6 rpm, as Bak et al. 2013 Table 3.5), read
# against the hub-height wind filtered with 12.5 s (control/baseline_controller.cpp). To change it:
#   min_pitch_schedule: {wind_speed: [4, 5, 6, 7, 8], pitch_deg: [...]}   # a table of your own
#   min_speed_pitch: optimal    # the pitch of the most power on this rotor, computed at set-up
#   min_speed_pitch: fixed      # the pitch stays at 0 below rated
controller: {type: baseline, preset: dtu10mw_land}
