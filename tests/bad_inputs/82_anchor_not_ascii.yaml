name: x
scene: &é {}
