format: gimbal-scene/1
render: {cameras: {a: 3, b: {follow: [1]}}, trails: [3], plots: [3, {y: {a: 1}}]}
