format: gimbal-scene/1
states: [{name: s, rate: [1]}]
