# The single robot of single.yaml with its camera connector at pin level:
# the OV7670's output side and the PPI receive front end run as Verilated
# RTL (rtl/top/cam_ppi.sv, docs/rtl.md) instead of the transaction-level
# models. Add `--set m1.camera.vcd=pins.vcd` for the pins' waveform
# (camera.vcd_from / camera.vcd_until choose the window, default 0-100 ms).
organism:
  name: single_rtl_camera
  until: 2s

modules:
  - id: 1
    role: camera
    firmware: organism_node.elf
    mac: 3a:15:02:56:44:41
    args: master=1 frames=0
    camera: {sensor: ov7670}
    properties:
      camera.model: rtl
