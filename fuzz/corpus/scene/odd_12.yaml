format: gimbal-scene/1
outputs: [3, {reaction: [1]}, {velocity: {a: 1}}, {energy: 3}, {name: [1], value: [2]}, {foo: 1}]
