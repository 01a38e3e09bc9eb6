format: gimbal-scene/1
parameters: 3
simulation: 3
outputs: 3
render: 3
ground: 3
states: [3]
