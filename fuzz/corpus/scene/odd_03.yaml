format: gimbal-scene/1
bodies: [3, [1], {name: [1]}]
