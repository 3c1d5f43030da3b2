# testbench
