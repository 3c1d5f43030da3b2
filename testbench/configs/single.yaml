# A single robot: one BF537 module with its camera and no network (the SRV-1
# style swarm robot of Ch. 3.1 runs alone). Its EMAC has no cable.
organism:
  name: single
  until: 2s

modules:
  - id: 1
    role: camera
    firmware: organism_node.elf
    mac: 3a:15:02:56:44:41
    args: master=1 frames=0
    camera: {sensor: ov7670}
