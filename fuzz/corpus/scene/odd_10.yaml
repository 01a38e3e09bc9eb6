format: gimbal-scene/1
render: {size: 3, views: 3, cameras: 3, trails: 3, plots: 3, strip: 3, ground: [1]}
