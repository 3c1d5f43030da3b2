# One robot with its camera connector at pin level (the OV7670's output
# side and the PPI receive front end as Verilated RTL, rtl/top/cam_ppi.sv)
# and the FPGA Hessian accelerator on its expansion bus (Verilated
# rtl/accel/hessian_accel.sv on async bank 3, interrupt on PF6; docs/rtl.md).
# accel_camera.elf captures a QVGA frame and runs the SURF detector on it
# twice, on the core alone and with the response layers on the accelerator,
# and checks that the keypoints are the same (firmware/apps/accel_camera).
# `--set m1.accel.clock=50MHz` slows the FPGA down.
organism:
  name: single_rtl_camera_accel
  until: 3s

modules:
  - id: 1
    role: camera
    firmware: accel_camera.elf
    mac: 3a:15:02:56:44:42
    args: frames=1
    camera: {sensor: ov7670}
    properties:
      camera.model: rtl
      accel.enabled: true
