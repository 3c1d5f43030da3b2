// The camera connector of a module at pin level: the OV7670's output side
// driving the BF537 PPI's receive front end (PCLK on PPI_CLK, HREF on
// PPI_FS1, VSYNC on PPI_FS2, D7:0 on PPI7:0, PPI15:8 and FS3 unconnected
// and read as 0). One Verilated model for both keeps the simulation to one
// evaluation per master clock (models/rtl/rtl_camera.cc drives it).
//
// The PPI samples at PCLK's rising edge (falling with POLC). The sensor's
// pins change only at rising edges of its master clock, so what the PPI sees
// at a sample edge is what the pins hold just before the next master edge:
// here the PPI's logic (rtl/ppi/ppi_rx_core.sv) runs on the master clock,
// enabled at the master edge that ends the interval holding a sample edge
// (or at the edge itself, when the sample edge coincides with it), and takes
// the same values. Both blocks then advance at one clock edge; the samples'
// times are the wrapper's (docs/rtl.md "Time and synchronisation").
module cam_ppi (
    input logic clk,        // sensor master clock (XCLK after the DBLV PLL)
    input logic sensor_rst, // sensor timing restart (COM7 reset, power-on)
    input logic ppi_rst,

    input logic [ 7:0] reg_clkrc,
    input logic [ 7:0] reg_com3,
    input logic [ 7:0] reg_com7,
    input logic [ 7:0] reg_com10,
    input logic [ 7:0] reg_com14,
    input logic [ 7:0] reg_dcw,
    input logic [ 7:0] reg_hstart,
    input logic [ 7:0] reg_hstop,
    input logic [ 7:0] reg_href,
    input logic [ 7:0] reg_vstrt,
    input logic [ 7:0] reg_vstop,
    input logic [ 7:0] reg_vref,
    input logic [11:0] line_tp,
    input logic [11:0] frame_lines,

    output logic        rd_en,
    output logic [ 9:0] rd_line,
    output logic [10:0] rd_col,
    input  logic [ 7:0] rd_data,

    input logic [15:0] ppi_control,
    input logic [15:0] ppi_count,
    input logic [15:0] ppi_delay,
    input logic [15:0] ppi_frame,

    input  logic        fifo_ready,
    output logic        word_valid,
    output logic [15:0] word,
    output logic        word_half,
    output logic        ovr,
    output logic        ft_err,
    output logic        line_end,
    output logic        ppi_frame_start,
    output logic        ppi_sampled,  // the PPI took a sample at the last edge
    output logic        pclk_undivided,  // PCLK is the (inverted) master clock

    // The pins, for waveforms.
    output logic       pclk,
    output logic       href,
    output logic       vsync,
    output logic [7:0] d,
    output logic       frame_start,
    output logic       line_next
);
  ov7670_video sensor (
      .clk(clk),
      .rst(sensor_rst),
      .reg_clkrc(reg_clkrc),
      .reg_com3(reg_com3),
      .reg_com7(reg_com7),
      .reg_com10(reg_com10),
      .reg_com14(reg_com14),
      .reg_dcw(reg_dcw),
      .reg_hstart(reg_hstart),
      .reg_hstop(reg_hstop),
      .reg_href(reg_href),
      .reg_vstrt(reg_vstrt),
      .reg_vstop(reg_vstop),
      .reg_vref(reg_vref),
      .line_tp(line_tp),
      .frame_lines(frame_lines),
      .rd_en(rd_en),
      .rd_line(rd_line),
      .rd_col(rd_col),
      .rd_data(rd_data),
      .pclk(pclk),
      .href(href),
      .vsync(vsync),
      .d(d),
      .frame_start(frame_start),
      .line_next(line_next),
      .pclk_undivided(pclk_undivided)
  );

  // The PPI's sample edges: undivided, PCLK toggles within every master
  // clock, so each master edge closes an interval holding exactly one; a
  // divided PCLK changes at master edges (from a flop), and a sample edge
  // there is taken with the values after it, i.e. at the next master edge.
  wire  sample_level = pclk ^ ppi_control[14];  // before the edge: the level after the last one
  logic sample_level_q;
  wire  sample_en = pclk_undivided || (sample_level && !sample_level_q);
  always_ff @(posedge clk) begin
    if (ppi_rst) begin
      sample_level_q <= 1'b0;
      ppi_sampled <= 1'b0;
    end else begin
      sample_level_q <= sample_level;
      ppi_sampled <= sample_en;
    end
  end

  ppi_rx_core ppi (
      .clk(clk),
      .sample_en(sample_en),
      .rst(ppi_rst),
      .control(ppi_control),
      .count(ppi_count),
      .delay(ppi_delay),
      .frame(ppi_frame),
      .fs1(href),
      .fs2(vsync),
      .fs3(1'b0),
      .data({8'd0, d}),
      .fifo_ready(fifo_ready),
      .word_valid(word_valid),
      .word(word),
      .word_half(word_half),
      .ovr(ovr),
      .ft_err(ft_err),
      .line_end(line_end),
      .frame_start(ppi_frame_start)
  );
endmodule
