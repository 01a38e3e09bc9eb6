format: gimbal-scene/1
3
