# The manchester-vehicle1 car on a realistic track (examples/realistic-track/README.md): the R = 1000 m curve
# with 100 mm cant and clothoids, ERRI low irregularities, 140 km/h (131 mm cant deficiency),
# rigid track with a rail mass under each wheel (the default; track.rail_body) and a creep law
# that saturates at mu N. Every scenario of the matrix is this file with --set overrides
# (scripts/run-scenario-matrix prints the commands it runs).
#
# Sample runs:
#   ferro run examples/realistic-track/manchester-vehicle1.yaml --out out/rt-manchester-vehicle1
#   ferro run examples/realistic-track/manchester-vehicle1.yaml --out out/rt-r300 --set track.model=curve-r300.yaml \
#       --set run.speed_kmh=80 --set run.start_s=70 --set run.duration=14 \
#       --set contact.contact.normal_model=kik_piotrowski    # flange-root contact: the non-Hertzian patch
#   ferro run examples/realistic-track/manchester-vehicle1.yaml --out out/rt-flex --track flexible --set run.duration=2
name: manchester-vehicle1-realistic-track
description: >-
  manchester-vehicle1, R = 1000 m curve with 100 mm cant, ERRI low irregularities, 140 km/h, rigid track.

vehicle:
  model: ../manchester-vehicle1/vehicle.yaml
  wheelsets: [bogie_front.wheelset_front, bogie_front.wheelset_rear,
              bogie_rear.wheelset_front, bogie_rear.wheelset_rear]
  carbody: carbody
  bogie_frames: [bogie_front.frame, bogie_rear.frame]   # EN 14363 ÿ+, z̈+
  floor_height: 1.2            # m above the top of rail: the EN 12299 floor measuring points

contact: contact-manchester-vehicle1.yaml

track:
  model: curve-r1000.yaml
  run_on: [rigid]
  # The FE track (--track flexible): a 60 m window of it travels with the car, on the curve and
  # the irregularities as on straight track (docs/cosim.md section 2a); `whole` integrates every
  # element of the 690 m track instead (about 10 times slower).
  extent: window
  rail_axis_depth_mm: 91.05

run:
  speed_kmh: 140
  # From the straight (carbody centre at s = 70 m) through
  # the entry clothoid (100-220 m) into the arc (220-520 m): 10 s at 140 km/h travel 389 m.
  duration: 10
  start_s: 70
  initial_lateral_offset_mm: 0
  skip_time: 1
  irregularity_run_in: 20
  time_step: 1.0e-4
  output_every: 10
  vtk_every: 0
  deployment: in_process

vehicle_integrator: {method: adams, rtol: 1.0e-5, atol: 1.0e-7}
