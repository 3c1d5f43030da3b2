// Receive front end of the ADSP-BF537 parallel peripheral interface (PPI):
// general-purpose receive modes with external frame syncs (ADSP-BF537
// Hardware Reference, "Parallel Peripheral Interface"; register bits as in
// orgsim/bf537.h). Everything runs on PPI_CLK, the sample edge chosen by
// POLC (the logic is rtl/ppi/ppi_rx_core.sv, every edge a sample); the
// memory-mapped registers are inputs (the register file lives in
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
module ppi_rx (
    input logic ppi_clk,
    input logic rst,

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
  // The sample edge: rising edge of PPI_CLK, or falling with POLC.
  ppi_rx_core core (
      .clk(ppi_clk ^ control[14]),
      .sample_en(1'b1),
      .rst(rst),
      .control(control),
      .count(count),
      .delay(delay),
      .frame(frame),
      .fs1(fs1),
      .fs2(fs2),
      .fs3(fs3),
      .data(data),
      .fifo_ready(fifo_ready),
      .word_valid(word_valid),
      .word(word),
      .word_half(word_half),
      .ovr(ovr),
      .ft_err(ft_err),
      .line_end(line_end),
      .frame_start(frame_start)
  );
endmodule
