format: gimbal-scene/1
parameters: {k: 10, c: "k/2"}
bodies:
  - {name: a, mass: 1, inertia: [1, 1, 1], position: [0, 0, 1]}
joints:
  - {name: j, type: revolute, body1: ground, body2: a, at: [0, 0, 0], axis: [0, 0, 1], drive: "sin(2*pi*t)+angle(j)"}
forces:
  - {name: s, type: spring-damper, body1: ground, point1: [0, 0, 2], body2: a, point2: [0, 0, 0], stiffness: "k*(1+l)", damping: "c*ldot", actuator: "fx(j)"}
states:
  - {name: z, initial: 0, rate: "-z + x(a)"}
simulation: {end_time: 1, frame_rate: 1e300}
outputs: [{name: m, value: "state(z)*2"}]
