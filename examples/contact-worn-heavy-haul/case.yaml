# Worn, measured profiles: a high-mileage wheel on a worn high rail of a North American heavy-haul
# line (both courtesy of K. Oldknow, from CONTACT's test bank, Apache-2.0; data/profiles/README.md).
# The set-up of CONTACT's test case t1_force_cp: gauge 1435.1 mm at 15.875 mm (5/8 in) below the
# top of rail, flange-back distance 1347.4 mm, r0 = 444 mm; G = 82 GPa, nu = 0.28. The wheel file
# measures y from its flange back; the tape circle is put 70 mm from it (a datum only: the wheel's
# place on the axle is set by the flange back and does not change with it).
#
# Sample runs:
#   ferro contact  examples/contact-worn-heavy-haul/case.yaml --out out/worn-contact
#   ferro conicity examples/contact-worn-heavy-haul/case.yaml --out out/worn-conicity
#   ferro contact  examples/contact-worn-heavy-haul/case.yaml --out out/worn-kp --set contact.normal_model=kik_piotrowski
# The comparison with CONTACT's published result of that pose (two patches: a wide conformal tread
# patch and the gauge corner) is tests/contact/worn_profile_contact_test.cpp (docs/validation.md).
wheelset:
  back_to_back_mm: 1347.4
  wheels:
    left: {profile: ../../data/profiles/worn_high_mileage.prw, nominal_radius_mm: 444, flange_back_mm: -70,
           tape_circle_y_mm: 70}
track:
  gauge_mm: 1435.1
  gauge_depth_mm: 15.875
  rails:
    left: {profile: ../../data/profiles/site_b_hr.prr, inclination: 0}
contact:
  wheel_material: {E: 2.0992e11, nu: 0.28}
  rail_material: {E: 2.0992e11, nu: 0.28}
  creep_model: fastsim
  friction: 0.35
sweep:
  wheel_load: 127000
  speed: 2
  lateral_mm: {from: 0, to: 16, step: 0.5}
  yaw_mrad: {from: 0, to: 5}
conicity:
  lateral_range_mm: 14
  lateral_step_mm: 0.1
  amplitudes_mm: {from: 0.5, to: 8, step: 0.5}
