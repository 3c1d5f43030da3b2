# The 3-module organism of Ch. 7 (figures.md §2): the master (3A:15:02:56:44:40)
# with the camera and two slaves (:46 and :47) that only process. Ch. 7's
# measurements used master + one slave; the third module is as §5 of
# figures.md describes the organism. One switch joins them (an assumption).
organism:
  name: organism3
  seed: 1
  until: 3s

modules:
  - id: 1
    role: camera
    firmware: organism_node.elf
    mac: 3a:15:02:56:44:40
    args: master=1 send_to=2 frames=0
    camera: {sensor: ov7670}
  - id: 2
    role: worker
    firmware: organism_node.elf
    mac: 3a:15:02:56:44:46
  - id: 3
    role: worker
    firmware: organism_node.elf
    mac: 3a:15:02:56:44:47

switch:
  name: sw
  ports: 4

links:
  - {name: l1, between: [1, switch.0]}
  - {name: l2, between: [2, switch.1]}
  - {name: l3, between: [3, switch.2]}
