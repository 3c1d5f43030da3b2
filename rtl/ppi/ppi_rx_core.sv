// Receive front end of the ADSP-BF537 parallel peripheral interface (PPI):
// general-purpose receive modes with external frame syncs (ADSP-BF537
// Hardware Reference, "Parallel Peripheral Interface"; register bits as in
// orgsim/bf537.h). The logic of rtl/ppi/ppi_rx.sv: a sample is taken at a
// rising edge of `clk` with `sample_en` set. ppi_rx.sv runs it on PPI_CLK
// (the edge chosen by POLC, every edge a sample); rtl/top/cam_ppi.sv runs it
// on the sensor's master clock, enabled at the master edge that follows a
// PCLK sample edge (docs/rtl.md). The memory-mapped registers are inputs (the register file lives in
// the system-clock domain and software changes them only while PORT_EN is
// clear, so they are quasi-static here).
//
//   PORT_CFG 00 (1 sync):   every FS1 assertion starts a line;
//   PORT_CFG 10 (2/3 syncs): an FS2 assertion starts a frame, then each of
//                           the next PPI_FRAME FS1 assertions a line; FS3
//                           (a field input) is sampled and has no effect on
//                           the data;
//   a line:  PPI_DELAY samples skipped, then PPI_COUNT + 1 taken, the sample
//            at the FS1 edge counting as the first; SKIP_EN drops every
//            other taken sample (the odd ones, or the even ones with SKIP_EO);
//   data:    DLEN bits (8..16) of PPI15:0; with PACK_EN and 8-bit data two
//            samples make a word, the first in the low byte;
//   POLS:    frame syncs active low; POLC: samples on the falling edge.
// Out: one word per `word_valid` (at the sample edge that completes it);
// `fifo_ready` low means the DMA side cannot take it: the word is lost and
// `ovr` pulses. `ft_err` pulses at a frame start when the previous frame
// had another number of lines than PPI_FRAME. `line_end` pulses after a
// line's last sample.
module ppi_rx_core (
    input logic clk,
    input logic sample_en,
    input logic rst,  // synchronous, at any edge of clk

    input logic [15:0] control,  // PPI_CONTROL
    input logic [15:0] count,    // PPI_COUNT
    input logic [15:0] delay,    // PPI_DELAY
    input logic [15:0] frame,    // PPI_FRAME

    input logic        fs1,
    input logic        fs2,
    input logic        fs3,
    input logic [15:0] data,

    input  logic        fifo_ready,
    output logic        word_valid,
    output logic [15:0] word,
    output logic        word_half,  // only the low byte (PACK_EN, odd sample count)
    output logic        ovr,
    output logic        ft_err,
    output logic        line_end,
    output logic        frame_start
);
  // PPI_CONTROL fields.
  wire        port_en = control[0];
  wire        port_dir = control[1];
  wire [ 1:0] xfr_type = control[3:2];
  wire [ 1:0] port_cfg = control[5:4];
  wire        pack_en = control[7];
  wire        skip_en = control[9];
  wire        skip_eo = control[10];
  wire [ 2:0] dlen = control[13:11];
  wire        pols = control[15];

  wire        mode_one_sync = port_cfg == 2'b00;
  wire        mode_ext_syncs = port_cfg == 2'b10;

  logic fs1_was, fs2_was, fs3_q;  // the syncs' active levels at the last sample
  logic        synced;  // a frame start seen since enabling (2/3 syncs)
  logic [15:0] lines;  // FS1 lines of this frame
  logic        in_line;
  logic [16:0] pos;  // sample within the line (0 = the FS1 edge)
  logic [ 7:0] low_byte;
  logic        have_low;

  // The decisions of a sample are local to the sample edge's block, so that
  // a simulator computes them once per sample, not at every change of the
  // pins or registers (the logic is the same).
  always_ff @(posedge clk) begin : sample_edge
    // Active levels of the syncs and their edges since the last sample.
    logic fs1_on, fs2_on, fs1_edge, fs2_edge;
    logic line_go, active, taken, last;  // does this sample start a line, ...
    logic [16:0] cur;
    logic k_odd;  // taken sample number cur - PPI_DELAY is odd
    logic [15:0] sample;
    logic receiving, packing;
    logic [4:0] data_bits;
    receiving = port_en && !port_dir && xfr_type == 2'b11 && (mode_one_sync || mode_ext_syncs);
    // Packing applies to 8-bit data only.
    packing = pack_en && dlen == 3'd0;
    // DLEN: 000 8 bits, 001 10 bits, 010..111 11..16 bits.
    data_bits = (dlen == 3'd0) ? 5'd8 : 5'd9 + 5'(dlen);
    fs1_on = fs1 ^ pols;
    fs2_on = fs2 ^ pols;
    fs1_edge = fs1_on && !fs1_was;
    fs2_edge = fs2_on && !fs2_was;
    line_go = receiving && !in_line && fs1_edge &&
              (mode_one_sync || (synced && !fs2_edge && lines < frame));
    active = in_line || line_go;
    cur = line_go ? 17'd0 : pos;
    k_odd = cur[0] ^ delay[0];
    taken = active && cur >= 17'(delay) && !(skip_en && (!k_odd == skip_eo));
    last = active && cur == 17'(delay) + 17'(count);
    sample = data & 16'((17'd1 << data_bits) - 17'd1);
    if (rst) begin
      fs1_was <= 1'b0;
      fs2_was <= 1'b0;
      fs3_q <= 1'b0;
      synced <= 1'b0;
      lines <= 16'd0;
      in_line <= 1'b0;
      pos <= 17'd0;
      low_byte <= 8'd0;
      have_low <= 1'b0;
      word_valid <= 1'b0;
      word <= 16'd0;
      word_half <= 1'b0;
      ovr <= 1'b0;
      ft_err <= 1'b0;
      line_end <= 1'b0;
      frame_start <= 1'b0;
    end else if (sample_en) begin
      fs1_was <= fs1_on;
      fs2_was <= fs2_on;
      fs3_q <= fs3;
      word_valid <= 1'b0;
      word_half <= 1'b0;
      ovr <= 1'b0;
      ft_err <= 1'b0;
      line_end <= 1'b0;
      frame_start <= 1'b0;
      if (!receiving) begin
        synced <= 1'b0;
        lines <= 16'd0;
        in_line <= 1'b0;
        have_low <= 1'b0;
      end else begin
        if (mode_ext_syncs && fs2_edge) begin
          if (synced && lines != frame) ft_err <= 1'b1;
          synced <= 1'b1;
          lines <= 16'd0;
          frame_start <= 1'b1;
        end else if (mode_ext_syncs && synced && fs1_edge) begin
          // Lines past PPI_FRAME are counted, not taken.
          if (lines != 16'hFFFF) lines <= lines + 16'd1;
        end
        if (active) begin
          in_line <= !last;
          pos <= cur + 17'd1;
          if (taken && packing && !have_low && !last) begin
            low_byte <= sample[7:0];
            have_low <= 1'b1;
          end else if (taken || (last && packing && have_low)) begin
            // A whole word, or at the line's end a byte left alone (an odd
            // number of packed samples).
            word_valid <= fifo_ready;
            ovr <= !fifo_ready;
            if (!packing) word <= sample;
            else if (!taken) word <= {8'd0, low_byte};
            else if (have_low) word <= {sample[7:0], low_byte};
            else word <= {8'd0, sample[7:0]};
            word_half <= packing && !(taken && have_low);
            have_low <= 1'b0;
          end
          if (last) line_end <= 1'b1;
        end
      end
    end
  end

  // FLD_SEL and DMA32 (not modelled), POLC (the caller's clock), the field
  // input.
  wire unused_ok = &{1'b0, fs3_q, control[14], control[8], control[6]};
endmodule
