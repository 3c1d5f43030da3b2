# The 4-module organism with module 3's power pulled at 3 s and restored at
# 5.5 s (issue acceptance: the others mark it inactive between 5.0 and 5.2 s,
# and back again after the power returns). Module 1 sends one frame only.
organism:
  name: power_fault
  until: 7s
modules:
  - {id: 1, role: camera, firmware: organism_node.elf, mac: "3a:15:02:56:44:41", args: master=1 send_to=2 frames=1, camera: {sensor: ov7670}}
  - {id: 2, role: worker, firmware: organism_node.elf, mac: "3a:15:02:56:44:42"}
  - {id: 3, role: worker, firmware: organism_node.elf, mac: "3a:15:02:56:44:43"}
  - {id: 4, role: worker, firmware: organism_node.elf, mac: "3a:15:02:56:44:44"}
switch: {name: sw, ports: 5}
links:
  - {name: l1, between: [1, switch.0]}
  - {name: l2, between: [2, switch.1]}
  - {name: l3, between: [3, switch.2]}
  - {name: l4, between: [4, switch.3]}
faults:
  - {at: 3s, power_off: 3}
  - {at: 5.5s, power_on: 3}
