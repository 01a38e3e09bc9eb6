format: gimbal-scene/1
bodies: 3
