format: gimbal-scene/1
forces: [3, {type: 3}, {name: f, type: force, body: 3, force: 3}]
