# expect: 10:1 pedestrian speed_table extrapolates to a speed of
# two close points extrapolate to a negative speed at 1.6 Hz
name: Paper footbridge, 30 m span
bridge:
  span: 30 m
  E: 2.05e5 MPa
  I: 0.02524986 m^4
  mass: 1.103 t/m
  damping: 1 %
pedestrian:
  speed_table: [{step_frequency: 2.0 Hz, speed: 0.3 m/s}, {step_frequency: 2.1 Hz, speed: 2.0 m/s}]
methods: [allen-murray]
