// Camera output timing of an OmniVision-style sensor (OV7670 family) as the
// BF537 PPI sees it: one pixel-clock enable per byte, HREF high while a line's
// bytes are valid, VSYNC high for a number of line times at the start of a
// frame. YUV422 delivers two bytes per pixel.
module cam_timing #(
    parameter int WIDTH = 640,        // pixels per line
    parameter int HEIGHT = 480,       // lines per frame
    parameter int BYTES_PER_PIXEL = 2,
    parameter int HBLANK = 144,       // byte clocks of horizontal blanking
    parameter int VSYNC_LINES = 3,    // line times VSYNC stays high
    parameter int VBLANK_LINES = 17   // further blank line times before the first line
) (
    input  logic        clk,
    input  logic        rst,
    output logic        href,
    output logic        vsync,
    output logic [15:0] line,   // current active line (valid while href)
    output logic [15:0] column  // byte index inside the line (valid while href)
);
  localparam int LINE_BYTES = WIDTH * BYTES_PER_PIXEL;
  localparam int LINE_CLOCKS = LINE_BYTES + HBLANK;
  localparam int FRAME_LINES = VSYNC_LINES + VBLANK_LINES + HEIGHT;

  logic [15:0] hcount;
  logic [15:0] vcount;

  always_ff @(posedge clk) begin
    if (rst) begin
      hcount <= 0;
      vcount <= 0;
    end else if (hcount == 16'(LINE_CLOCKS - 1)) begin
      hcount <= 0;
      vcount <= (vcount == 16'(FRAME_LINES - 1)) ? 16'd0 : vcount + 16'd1;
    end else begin
      hcount <= hcount + 16'd1;
    end
  end

  wire active_line = vcount >= 16'(VSYNC_LINES + VBLANK_LINES);
  assign vsync  = vcount < 16'(VSYNC_LINES);
  assign href   = active_line && hcount < 16'(LINE_BYTES);
  assign line   = vcount - 16'(VSYNC_LINES + VBLANK_LINES);
  assign column = hcount;
endmodule
