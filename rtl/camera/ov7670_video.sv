// Output side of the OmniVision OV7670 camera: PCLK, HREF, VSYNC and D[7:0]
// with the line and frame timing its registers select (OV7670 datasheet
// V1.4, "VGA Frame Timing", "Horizontal Timing", register table; docs/rtl.md).
//
// The picture itself (array, ISP, YUV conversion) is outside: the block asks
// for byte `rd_col` of output line `rd_line` with `rd_en` and takes `rd_data`
// at the next rising clock edge, as from a synchronous line-buffer RAM.
//
// Clocks and counters:
//   clk        the sensor's master clock, XCLK after the DBLV PLL;
//   CLKRC      divides it into the internal pixel clock (bit 6: no division,
//              else CLKRC[5:0] + 1);
//   COM14[4]   divides the pixel clock once more for PCLK and the data
//              (2^COM14[2:0], at most 16);
//   a line is 2 * line_tp pixel clocks (tP = 2 pixel clocks for YUV 4:2:2),
//   a frame `frame_lines` lines (784 and 510 on the OV7670).
// Vertical: VSYNC for the first 3 lines, the window VSTRT..VSTOP (10 bits
// with VREF[1:0]/[3:2]) starts at line 20 for the reset value 12 and moves
// with it; output line k is window line floor(k * window / height).
// Horizontal: HREF starts with the line for HSTART = 136 (11 bits with
// HREF[2:0], the reset value) and moves with it; it stays high for the
// output width's bytes (cropped to HSTOP - HSTART).
// Registers are latched at each frame start, as the sensor applies them.
//
// The counters run one master clock ahead of the pins: the cycle the pins
// show position p, the counters hold p + 1 and the byte for p + 1 is read.
module ov7670_video (
    input logic clk,
    input logic rst,  // restart: the next rising edge after it puts a new frame on the pins

    input logic [ 7:0] reg_clkrc,   // 0x11
    input logic [ 7:0] reg_com3,    // 0x0C
    input logic [ 7:0] reg_com7,    // 0x12
    input logic [ 7:0] reg_com10,   // 0x15
    input logic [ 7:0] reg_com14,   // 0x3E
    input logic [ 7:0] reg_dcw,     // 0x72 SCALING_DCWCTR
    input logic [ 7:0] reg_hstart,  // 0x17
    input logic [ 7:0] reg_hstop,   // 0x18
    input logic [ 7:0] reg_href,    // 0x32
    input logic [ 7:0] reg_vstrt,   // 0x19
    input logic [ 7:0] reg_vstop,   // 0x1A
    input logic [ 7:0] reg_vref,    // 0x03
    input logic [11:0] line_tp,     // pixel times per line (784)
    input logic [11:0] frame_lines, // lines per frame (510)

    output logic        rd_en,
    output logic [ 9:0] rd_line,
    output logic [10:0] rd_col,
    input  logic [ 7:0] rd_data,

    output logic       pclk,
    output logic       href,
    output logic       vsync,
    output logic [7:0] d,

    output logic frame_start,  // the pins show the first cycle of a frame
    output logic line_next,  // the next rising edge starts a line in the counters
    output logic pclk_undivided  // PCLK is the (inverted) master clock; not a pin
);
  localparam int VSYNC_LINES = 3;  // datasheet: VSYNC high for 3 tLINE
  localparam int FIRST_LINE = 20;  // 3 + 17 tLINE before the first HREF
  localparam int VSTART_RESET = 12;  // {VSTRT 0x03, VREF[1:0] 0}
  localparam int HSTART_RESET = 136;  // {HSTART 0x11, HREF[2:0] 0}
  localparam int ARRAY_LINES = 480;

  // ---- configuration latched at the frame start ----------------------------
  logic [ 6:0] c_clkrc_div;  // master clocks per pixel clock, 1..64
  logic [ 4:0] c_pclk_div;  // pixel clocks per byte, 1..16
  logic [11:0] c_byte_half;  // half the master clocks per byte (PCLK high from there)
  logic        c_pclk_undivided;  // one master clock per byte
  logic [11:0] c_line_clocks;  // pixel clocks per line
  logic [11:0] c_frame_lines;
  logic [11:0] c_href_offset;  // pixel clocks from line start to HREF
  logic [11:0] c_first_line;  // sensor line of the window's first line
  logic [ 9:0] c_window;  // window lines (A)
  logic [ 9:0] c_height;  // output lines (H <= A)
  logic        c_href_low, c_vsync_low, c_pclk_rev;

  // Decoding of the register inputs, evaluated only when latching (the
  // registers do not cost anything between frame starts).
  // Output size: COM7 CIF/QVGA/QCIF, else VGA down-sampled by DCW
  // (COM3[2]) by 2^n per direction (n = 0..3).
  // com7_size = COM7[5:3], dcw_on = COM3[2], dcw_shift = its DCWCTR field.
  function automatic logic [9:0] output_width(input logic [2:0] com7_size, input logic dcw_on,
                                              input logic [1:0] dcw_shift);
    if (com7_size[2]) return 10'd352;
    if (com7_size[1]) return 10'd320;
    if (com7_size[0]) return 10'd176;
    if (dcw_on) return 10'd640 >> dcw_shift;
    return 10'd640;
  endfunction

  function automatic logic [9:0] output_height(input logic [2:0] com7_size, input logic dcw_on,
                                               input logic [1:0] dcw_shift);
    if (com7_size[2]) return 10'd288;
    if (com7_size[1]) return 10'd240;
    if (com7_size[0]) return 10'd144;
    if (dcw_on) return 10'd480 >> dcw_shift;
    return 10'd480;
  endfunction

  // Horizontal window in tP: HSTART/HSTOP with HREF[2:0]/[5:3], wrapping at
  // the line end.
  function automatic logic [10:0] hwindow(input logic [10:0] start, input logic [10:0] stop,
                                          input logic [10:0] tp);
    return (stop >= start) ? stop - start : stop + tp - start;
  endfunction

  // Vertical window in lines (VSTRT/VSTOP with VREF), at most the array.
  function automatic logic [9:0] vwindow(input logic [9:0] start, input logic [9:0] stop);
    logic [9:0] lines = (stop > start) ? stop - start : 10'd1;
    return (lines > 10'(ARRAY_LINES)) ? 10'(ARRAY_LINES) : lines;
  endfunction

  function automatic logic [10:0] min11(input logic [10:0] a, input logic [10:0] b);
    return (a < b) ? a : b;
  endfunction

  // ---- position counters (one clock ahead of the pins) ----------------------
  logic [ 6:0] pre;  // master clock within the pixel clock
  logic [ 4:0] pph;  // pixel clock within the byte
  logic [11:0] hcount;  // pixel clock within the line
  logic [11:0] vcount;  // line within the frame
  logic [ 9:0] out_line;  // next output line
  logic [ 9:0] dda;  // (window line * H) mod A
  logic        line_is_output;  // the current line carries an output line
  logic [10:0] byte_index;

  wire         last_pre = pre == c_clkrc_div - 7'd1;
  wire         last_pph = pph == c_pclk_div - 5'd1;
  wire         last_h = hcount == c_line_clocks - 12'd1;
  wire         last_v = vcount == c_frame_lines - 12'd1;
  wire         wrap_frame = last_pre && last_h && last_v;

  // HREF window of the current line, in pixel clocks (its end latched with
  // the configuration: c_href_offset + bytes x pixel clocks per byte).
  logic [15:0] c_href_end;
  wire         h_active = line_is_output && hcount >= c_href_offset && 16'(hcount) < c_href_end;

  // The next line's window bookkeeping is local to the counters' block,
  // computed at a line's last clock only (the logic is the same as wires).
  always_ff @(posedge clk) begin : counters
    logic [ 6:0] clkrc_div;
    logic [ 4:0] pclk_div;
    logic [11:0] byte_clocks;
    logic [10:0] line_bytes;  // bytes per HREF
    logic [11:0] href_offset;
    logic [11:0] v_next;
    logic        in_window_next;
    logic [ 9:0] win_next, dda_next, outputs_done;
    logic [10:0] dda_sum;
    if (rst || wrap_frame) begin
      // Latch the configuration for the frame that starts.
      clkrc_div = reg_clkrc[6] ? 7'd1 : 7'(reg_clkrc[5:0]) + 7'd1;
      c_clkrc_div <= clkrc_div;
      // COM14[4]: PCLK divided by 2^COM14[2:0], at most 16.
      pclk_div = !reg_com14[4] ? 5'd1 : (reg_com14[2:0] > 3'd4) ? 5'd16 : 5'd1 << reg_com14[2:0];
      c_pclk_div <= pclk_div;
      byte_clocks = 12'(pclk_div) * 12'(clkrc_div);
      c_byte_half <= byte_clocks >> 1;
      c_pclk_undivided <= byte_clocks == 12'd1;
      c_line_clocks <= {line_tp[10:0], 1'b0};
      c_frame_lines <= frame_lines;
      line_bytes = min11(hwindow({reg_hstart, reg_href[2:0]}, {reg_hstop, reg_href[5:3]},
                                 line_tp[10:0]),
                         {1'b0, output_width(reg_com7[5:3], reg_com3[2], reg_dcw[1:0])}) << 1;
      // HREF moves with HSTART from its reset value (2 pixel clocks per tP).
      href_offset = ({reg_hstart, reg_href[2:0]} >= 11'(HSTART_RESET)) ?
                    {{reg_hstart, reg_href[2:0]} - 11'(HSTART_RESET), 1'b0} : 12'd0;
      c_href_offset <= href_offset;
      c_href_end <= 16'(href_offset) + 16'(line_bytes) * 16'(pclk_div);
      // The first window line moves with VSTRT (FIRST_LINE > VSTART_RESET:
      // the window never reaches into VSYNC).
      c_first_line <= 12'({reg_vstrt, reg_vref[1:0]}) + 12'(FIRST_LINE - VSTART_RESET);
      c_window <= vwindow({reg_vstrt, reg_vref[1:0]}, {reg_vstop, reg_vref[3:2]});
      c_height <= (output_height(reg_com7[5:3], reg_com3[2], reg_dcw[5:4]) <
                   vwindow({reg_vstrt, reg_vref[1:0]}, {reg_vstop, reg_vref[3:2]})) ?
                  output_height(reg_com7[5:3], reg_com3[2], reg_dcw[5:4]) :
                  vwindow({reg_vstrt, reg_vref[1:0]}, {reg_vstop, reg_vref[3:2]});
      c_href_low <= reg_com10[3];
      c_vsync_low <= reg_com10[1];
      c_pclk_rev <= reg_com10[4];
      pre <= 7'd0;
      pph <= 5'd0;
      hcount <= 12'd0;
      vcount <= 12'd0;
      out_line <= 10'd0;
      dda <= 10'd0;
      line_is_output <= 1'b0;
      byte_index <= 11'd0;
    end else begin
      pre <= last_pre ? 7'd0 : pre + 7'd1;
      if (last_pre) begin
        pph <= last_pph ? 5'd0 : pph + 5'd1;
        if (h_active && last_pph) byte_index <= byte_index + 11'd1;
        if (last_h) begin
          // Window bookkeeping for the line after the current one.
          v_next = last_v ? 12'd0 : vcount + 12'd1;
          in_window_next = v_next >= c_first_line && v_next < c_first_line + 12'(c_window);
          win_next = 10'(v_next - c_first_line);
          // Output line at window line s iff s*H mod A is 0 or above A - H.
          dda_sum = 11'(dda) + 11'(c_height);
          dda_next = (win_next == 10'd0) ? 10'd0 :
                     (dda_sum >= 11'(c_window)) ? 10'(dda_sum - 11'(c_window)) : 10'(dda_sum);
          outputs_done = out_line + (line_is_output ? 10'd1 : 10'd0);
          pph <= 5'd0;
          hcount <= 12'd0;
          vcount <= v_next;
          byte_index <= 11'd0;
          if (line_is_output) out_line <= out_line + 10'd1;
          if (in_window_next) begin
            // The first window line always carries output line 0.
            dda <= dda_next;
            line_is_output <= outputs_done < c_height &&
                (dda_next == 10'd0 || dda_next > c_window - c_height);
          end else begin
            line_is_output <= 1'b0;
          end
        end else begin
          hcount <= hcount + 12'd1;
        end
      end
    end
  end

  // Byte request for the position the counters hold; the pins show it next.
  assign rd_en = h_active && pph == 5'd0 && pre == 7'd0;
  assign rd_line = out_line;
  assign rd_col = byte_index;

  // ---- pins -----------------------------------------------------------------
  logic href_q, vsync_q, pclk_q, frame_start_q;
  // Total master clocks per byte and the position inside it.
  wire  [11:0] byte_phase = 12'(pph) * 12'(c_clkrc_div) + 12'(pre);
  always_ff @(posedge clk) begin
    if (rst) begin
      href_q <= 1'b0;
      vsync_q <= 1'b0;
      pclk_q <= 1'b0;
      d <= 8'd0;
      frame_start_q <= 1'b0;
    end else begin
      href_q <= h_active;
      vsync_q <= vcount < 12'(VSYNC_LINES);
      // PCLK falls when a byte starts (D changes) and rises half-way.
      pclk_q <= !c_pclk_undivided && byte_phase >= c_byte_half;
      d <= rd_en ? rd_data : (h_active ? d : 8'd0);
      frame_start_q <= pre == 7'd0 && hcount == 12'd0 && vcount == 12'd0;
    end
  end
  // Register bits with other functions (not modelled, docs/rtl.md).
  wire unused_ok = &{
    1'b0,
    line_tp[11],
    reg_clkrc[7],
    reg_com3[7:3],
    reg_com3[1:0],
    reg_com7[7:6],
    reg_com7[2:0],
    reg_com10[7:5],
    reg_com10[2],
    reg_com10[0],
    reg_com14[7:5],
    reg_com14[3],
    reg_dcw[7:6],
    reg_dcw[3:2],
    reg_href[7:6],
    reg_vref[7:4]
  };

  // One master clock per byte: PCLK is the inverted master clock, so D
  // changes on its falling edge and is stable at its rising edge
  // (COM10[4] reverses it).
  assign pclk_undivided = c_pclk_undivided;
  assign pclk = (pclk_undivided ? ~clk : pclk_q) ^ c_pclk_rev;
  assign href = href_q ^ c_href_low;
  assign vsync = vsync_q ^ c_vsync_low;
  assign frame_start = frame_start_q;
  // A model driving this block from a transaction-level simulation stops
  // here to sample register changes: the configuration latch (at a frame's
  // first line) happens at the next rising edge.
  assign line_next = last_pre && last_h;
endmodule
