// SURF Hessian-response accelerator: an FPGA block on an asynchronous bank
// of the BF537 EBIU (docs/rtl.md "FPGA vision accelerator"). It computes one
// response layer of the box-filter Hessian detector, bit for bit as
// vision/src/surf_fixed.c (fx_det: det in Q16, or the trace Dxx + Dyy in
// Q8), from the 8-bit image streamed in by memory DMA, and returns the
// layer's samples in row order for memory DMA to drain.
//
// Clock domains: everything runs on `clk` (the FPGA's own clock). The bus
// side (`bus_*`) is asynchronous to it: `bus_cs` (the bank's select with a
// read or write strobe) passes a two-flop synchroniser; address, direction
// and write data are stable while it is asserted (the EBIU's setup time),
// so they are sampled when the synchronised strobe rises (qualifier-based
// crossing). `bus_ardy` rises when the access is done (read data valid) and
// falls after the strobe does; the EBIU samples it as ARDY, so a full input
// FIFO or an empty output FIFO holds the access (back-pressure on the DMA),
// for at most ARDY_TIMEOUT clocks (then the access completes with an error
// flag: the bus never hangs).
//
// Datapath: the integral image is built row by row (one pixel per clock)
// into a line buffer of LMAX + 9 rows, stored modulo 2^IIB: every box sum
// of a filter up to LMAX is below 2^IIB, so modular differences give it
// exactly (as the uint32 arithmetic of osv__box). For a sample row y all
// rows are read at one column X per clock (block-RAM style, registered),
// the ten integral rows the filter needs picked from them;
// their five vertical differences go into shift registers, whose taps give
// the eight box sums of the sample centred at x = X - r - 1; then the
// normalisation (raw * m + 2^(sh-1)) >> sh (three 32 x 32 multipliers) and
// det = Dxx Dyy - Dxy^2 (two more, low 32 bits as the C int32 arithmetic).
// The whole pipeline stalls while the output FIFO is full.
//
// Registers (16 bit, byte offset in the bank, decoded modulo 32):
//   00 ID        RO  0xACC5
//   02 CTRL      bit 0 START (write 1), bit 1 IRQ_EN, bit 2 MODE (0 det,
//                1 trace), bit 3 ABORT (write 1: stop, empty the FIFOs),
//                bit 4 ODD (each row's first pixel is the high byte of its
//                first word: an image at an odd address, fed from the even
//                address below it)
//   04 STATUS    bit 0 BUSY, W1C: bit 1 DONE, bit 2 ERR_CFG, bit 3
//                ERR_WRITE (DATA_IN word dropped), bit 4 ERR_READ (DATA_OUT
//                read without data: 0)
//   06 WIDTH     image width, 2..WMAX     08 HEIGHT  image height, >= 2
//   0A LOBE      l of the filter size L = 3 l (l odd, 3 <= l, 3 l <= LMAX)
//   0C STEP_LOG2 sample step 1, 2, 4, 8 as 0..3
//   0E M_LO, 10 M_HI, 12 MXY_LO, 14 MXY_HI: the Dxx/Dyy and Dxy multipliers
//   16 SHIFTS    bits 5:0 sh, 13:8 shxy (1..62)
//   18 DATA_IN   WO  two pixels, the first in the low byte
//   1A DATA_OUT  RO  a sample's low half, then its high half
//   1C SAMPLES_X, 1E SAMPLES_Y  RO: the layer's columns and rows
// `irq` = IRQ_EN and (DONE or an error). `quiet`: nothing changes on the
// next clock unless a bus input does (lets a simulator skip idle clocks).
module hessian_accel #(
    parameter int WMAX = 320,
    parameter int LMAX = 51,
    parameter int IIB = 24,
    parameter int IN_DEPTH = 16,
    parameter int OUT_DEPTH = 16,
    parameter int ARDY_TIMEOUT = 1024
) (
    input logic clk,
    input logic rst,

    input  logic        bus_cs,
    input  logic        bus_we,
    input  logic [ 3:0] bus_addr,   // A4:1, the 16-bit register
    input  logic [15:0] bus_wdata,
    output logic [15:0] bus_rdata,
    output logic        bus_ardy,

    output logic irq,
    output logic quiet
);
  // Line-buffer rows: the L + 1 rows of a sample row, plus room for the
  // next sample row's input (step <= 8) to arrive while it is computed.
  localparam int NB = LMAX + 9;
  localparam int XW = $clog2(WMAX + 2);
  localparam int BW = $clog2(NB);
  localparam int HD = LMAX + 1;  // shift-register depth
  localparam int HW = $clog2(HD);
  localparam int IW = $clog2(IN_DEPTH + 1);
  localparam int OW = $clog2(OUT_DEPTH + 1);
  localparam int TW = $clog2(ARDY_TIMEOUT + 1);

  localparam logic [3:0] R_ID = 4'h0, R_CTRL = 4'h1, R_STATUS = 4'h2, R_WIDTH = 4'h3,
      R_HEIGHT = 4'h4, R_LOBE = 4'h5, R_STEP = 4'h6, R_M_LO = 4'h7, R_M_HI = 4'h8,
      R_MXY_LO = 4'h9, R_MXY_HI = 4'hA, R_SHIFTS = 4'hB, R_DATA_IN = 4'hC, R_DATA_OUT = 4'hD,
      R_SAMPLES_X = 4'hE, R_SAMPLES_Y = 4'hF;

  // ---- registers -----------------------------------------------------------
  logic irq_en, mode_trace, odd_start;
  logic [9:0] width, height;
  logic [5:0] lobe;
  logic [1:0] step_log2;
  logic [30:0] m_dd, m_xy;
  logic [5:0] sh_dd, sh_xy;
  logic busy, st_done, err_cfg, err_write, err_read;

  // Filter geometry of the configured lobe: L = 3 l, r = (L - 1) / 2,
  // m = (l - 1) / 2.
  wire  [7:0] fl = 8'(lobe) + 8'({lobe, 1'b0});
  wire  [7:0] fr = (fl - 8'd1) >> 1;
  wire  [7:0] fm = (8'(lobe) - 8'd1) >> 1;
  wire  [7:0] fll = 8'(lobe);
  // Sample ranges (osv__surf_range): lo = ceil(r / step),
  // hi = (n - 1 - r) / step when n - 1 - r >= 0.
  wire  [3:0] step = 4'd1 << step_log2;
  wire [10:0] r_up = 11'(fr) + 11'(step) - 11'd1;
  wire [10:0] lo = r_up >> step_log2;
  wire signed [11:0] wlim = 12'(width) - 12'sd1 - 12'(fr);
  wire signed [11:0] hlim = 12'(height) - 12'sd1 - 12'(fr);
  wire signed [11:0] jhi = wlim >>> step_log2;
  wire signed [11:0] ihi = hlim >>> step_log2;
  wire signed [11:0] nx_s = jhi - 12'(lo) + 12'sd1;
  wire signed [11:0] ny_s = ihi - 12'(lo) + 12'sd1;
  wire [10:0] samples_x = nx_s > 0 ? nx_s[10:0] : 11'd0;
  wire [10:0] samples_y = ny_s > 0 ? ny_s[10:0] : 11'd0;

  wire cfg_ok = width >= 10'd2 && 32'(width) <= WMAX && height >= 10'd2 && lobe[0] &&
                lobe >= 6'd3 && 32'(fl) <= LMAX && sh_dd != 6'd0 && sh_dd <= 6'd62 &&
                sh_xy != 6'd0 && sh_xy <= 6'd62;

  // ---- FIFOs -----------------------------------------------------------------
  logic [15:0] in_q[IN_DEPTH];
  logic [IW-1:0] in_count;
  logic [$clog2(IN_DEPTH)-1:0] in_rd, in_wr;
  logic [31:0] out_q[OUT_DEPTH];
  logic [OW-1:0] out_count;
  logic [$clog2(OUT_DEPTH)-1:0] out_rd, out_wr;
  logic out_half;  // the low half of the head was read
  wire in_full = 32'(in_count) == IN_DEPTH;
  wire in_empty = in_count == '0;
  wire out_full = 32'(out_count) == OUT_DEPTH;
  wire out_empty = out_count == '0;

  // ---- bus side: synchroniser and access state ------------------------------
  logic cs_s1, cs_s2, cs_s3;
  typedef enum logic [1:0] {
    A_IDLE,
    A_WAIT,
    A_ACK
  } acc_t;
  acc_t acc;
  logic acc_we;
  logic [3:0] acc_addr;
  logic [15:0] acc_wdata;
  logic [TW-1:0] acc_wait;
  wire cs_rise = cs_s2 && !cs_s3;

  // ---- integral writer -------------------------------------------------------
  logic [10:0] wr_row;  // integral row being written (1..height)
  logic [XW-1:0] wr_x;  // pixel column
  logic [BW-1:0] wr_bank;
  logic [IIB-1:0] wr_sum;
  logic [IIB-1:0] lb[NB][WMAX+1];
  logic [IIB-1:0] prev_row[WMAX+1];

  // ---- compute ---------------------------------------------------------------
  typedef enum logic [1:0] {
    C_WAIT,
    C_RUN,
    C_END
  } cmp_t;
  cmp_t cst;
  logic [10:0] c_i;  // sample row index
  logic [10:0] c_y;  // its pixel row
  logic [BW-1:0] c_bank;  // bank of integral row y - r
  logic [XW-1:0] c_x;  // integral column issued
  logic [IIB-1:0] hist_a[HD], hist_b[HD], hist_c[HD], hist_d[HD], hist_e[HD];
  logic s1v, s2v, s3v, s4v, s5v;
  logic signed [31:0] s2_xx, s2_yy, s2_xy;
  logic signed [63:0] s3_xx, s3_yy, s3_xy;
  logic signed [31:0] s4_xx, s4_yy, s4_xy;
  logic [31:0] s5_out;
  wire adv = !(s5v && out_full);

  // The writer may start row wr_row unless it would overwrite a row the
  // current sample row still reads (y - r .. y + r + 1): rows below
  // y - r + NB are free.
  wire [11:0] need_lo = 12'(c_y) - 12'(fr);
  wire centres_left = cst != C_END;
  wire wr_room = !centres_left || 12'(wr_row) < need_lo + 12'(NB);
  wire wr_active = busy && wr_row <= 11'(height);
  wire wr_go = wr_active && !in_empty && wr_room;
  // The pixel's byte in its word: the high one at odd positions in the row's words.
  wire wr_high = wr_x[0] ^ odd_start;
  wire [7:0] wr_pix = wr_high ? in_q[in_rd][15:8] : in_q[in_rd][7:0];
  wire wr_last = 32'(wr_x) == 32'(width) - 1;
  wire [IIB-1:0] wr_up = wr_row == 11'd1 ? '0 : prev_row[wr_x+1];
  wire [IIB-1:0] wr_rowsum = wr_sum + IIB'(wr_pix);
  wire [IIB-1:0] wr_ii = wr_up + wr_rowsum;

  // Rows complete: 0 .. wr_row - 1; sample row y needs up to y + r + 1.
  wire rows_ready = 12'(wr_row) >= 12'(c_y) + 12'(fr) + 12'd2;
  wire issue = busy && cst == C_RUN && adv;
  wire c_last = c_x == XW'(width);

  // The line buffer is read like block RAM: every row at column c_x on the
  // clock edge of the column's issue (registered read data, lb_q), then
  // integral rows y - r + k are picked from lb_q (column 0 and row 0 are
  // zero).
  logic [IIB-1:0] lb_q[NB];
  logic q_issue, q_out, q_row0, q_col0;
  logic [BW-1:0] q_bank;
  function automatic [BW-1:0] bank_of(input logic [BW-1:0] base, input logic [7:0] k);
    logic [8:0] s;
    s = 9'(base) + 9'(k);
    bank_of = s >= 9'(NB) ? BW'(s - 9'(NB)) : BW'(s);
  endfunction
  function automatic [IIB-1:0] ii_at(input logic [7:0] k);
    ii_at = (q_col0 || (q_row0 && k == 8'd0)) ? '0 : lb_q[bank_of(q_bank, k)];
  endfunction
  wire row0 = need_lo == 12'd0;
  wire [IIB-1:0] v_a = ii_at(fl) - ii_at(8'd0);
  wire [IIB-1:0] v_b = ii_at(fr + fm + 8'd1) - ii_at(fr - fm);
  wire [IIB-1:0] v_c = ii_at(fr + fll) - ii_at(fr - fll + 8'd1);
  wire [IIB-1:0] v_d = ii_at(fr) - ii_at(fr - fll);
  wire [IIB-1:0] v_e = ii_at(fr + fll + 8'd1) - ii_at(fr + 8'd1);

  // Is the sample centred at x = c_x - r - 1 one of the layer's?
  wire signed [11:0] cx_centre = 12'(c_x) - 12'(fr) - 12'sd1;
  wire [11:0] step_mask = 12'(step) - 12'd1;
  wire centre_out = cx_centre >= 12'sd0 && (cx_centre & step_mask) == 12'd0 &&
                    (cx_centre >>> step_log2) >= 12'(lo) && (cx_centre >>> step_log2) <= jhi;

  // Box sums from the taps (centre x = X - r - 1 where hist[0] is column X).
  function automatic [IIB-1:0] tap(input logic [IIB-1:0] h[HD], input logic [HW-1:0] k);
    tap = h[k];
  endfunction
  wire [IIB-1:0] box_yy = tap(hist_a, HW'(fr + 8'd1 - fll)) - tap(hist_a, HW'(fr + fll));
  wire [IIB-1:0] box_yym = tap(hist_b, HW'(fr + 8'd1 - fll)) - tap(hist_b, HW'(fr + fll));
  wire [IIB-1:0] box_xx = tap(hist_c, HW'(8'd0)) - tap(hist_c, HW'(fl));
  wire [IIB-1:0] box_xxm = tap(hist_c, HW'(fr - fm)) - tap(hist_c, HW'(fr + 8'd1 + fm));
  wire [IIB-1:0] box_xy1 = tap(hist_d, HW'(fr + 8'd1)) - tap(hist_d, HW'(fr + 8'd1 + fll));
  wire [IIB-1:0] box_xy2 = tap(hist_d, HW'(fr - fll)) - tap(hist_d, HW'(fr));
  wire [IIB-1:0] box_xy3 = tap(hist_e, HW'(fr + 8'd1)) - tap(hist_e, HW'(fr + 8'd1 + fll));
  wire [IIB-1:0] box_xy4 = tap(hist_e, HW'(fr - fll)) - tap(hist_e, HW'(fr));
  wire signed [31:0] raw_yy = 32'(box_yy) - 32'(box_yym) * 32'sd3;
  wire signed [31:0] raw_xx = 32'(box_xx) - 32'(box_xxm) * 32'sd3;
  wire signed [31:0] raw_xy = 32'(box_xy1) - 32'(box_xy2) - 32'(box_xy3) + 32'(box_xy4);

  function automatic signed [31:0] scale(input logic signed [63:0] p, input logic [5:0] sh);
    scale = 32'((p + (64'sd1 <<< (sh - 6'd1))) >>> sh);
  endfunction
  wire signed [31:0] d_xx = scale(s3_xx, sh_dd);
  wire signed [31:0] d_yy = scale(s3_yy, sh_dd);
  wire signed [31:0] d_xy = scale(s3_xy, sh_xy);
  wire [31:0] det = 32'(s4_xx * s4_yy) - 32'(s4_xy * s4_xy);
  wire [31:0] trace = s4_xx + s4_yy;

  // The last sample row's index.
  wire [10:0] last_row = samples_y - 11'd1;
  wire job_end = busy && cst == C_END && !q_issue && !s1v && !s2v && !s3v && !s4v && !s5v &&
                 out_empty;

  // ---- bus access handling -----------------------------------------------------
  // What an access does, evaluated when it arrives and while it waits.
  wire a_in = acc_addr == R_DATA_IN && acc_we;
  wire a_out = acc_addr == R_DATA_OUT && !acc_we;
  wire a_in_wait = a_in && busy && in_full;
  wire a_out_wait = a_out && busy && out_empty;
  wire a_timeout = 32'(acc_wait) >= ARDY_TIMEOUT;
  wire a_finish = !(a_in_wait || a_out_wait) || a_timeout;
  wire in_push = (acc == A_WAIT) && a_finish && a_in && busy && !in_full;
  wire out_pop_half = (acc == A_WAIT) && a_finish && a_out && !out_empty;
  wire wr_pop = wr_go && (wr_high || wr_last);
  wire in_pop = wr_pop;
  wire out_push = adv && s5v;
  wire out_pop = out_pop_half && out_half;
  wire ctrl_write = (acc == A_WAIT) && a_finish && acc_we && acc_addr == R_CTRL;
  wire start = ctrl_write && acc_wdata[0] && !busy;
  wire abort = ctrl_write && acc_wdata[3];

  logic [15:0] bus_read;
  always_comb begin
    unique case (acc_addr)
      R_ID: bus_read = 16'hACC5;
      R_CTRL: bus_read = {11'd0, odd_start, 1'b0, mode_trace, irq_en, 1'b0};
      R_STATUS: bus_read = {11'd0, err_read, err_write, err_cfg, st_done, busy};
      R_WIDTH: bus_read = {6'd0, width};
      R_HEIGHT: bus_read = {6'd0, height};
      R_LOBE: bus_read = {10'd0, lobe};
      R_STEP: bus_read = {14'd0, step_log2};
      R_M_LO: bus_read = m_dd[15:0];
      R_M_HI: bus_read = {1'b0, m_dd[30:16]};
      R_MXY_LO: bus_read = m_xy[15:0];
      R_MXY_HI: bus_read = {1'b0, m_xy[30:16]};
      R_SHIFTS: bus_read = {2'd0, sh_xy, 2'd0, sh_dd};
      R_DATA_IN: bus_read = 16'd0;
      R_DATA_OUT:
      bus_read = out_empty ? 16'd0 : (out_half ? out_q[out_rd][31:16] : out_q[out_rd][15:0]);
      R_SAMPLES_X: bus_read = {5'd0, samples_x};
      R_SAMPLES_Y: bus_read = {5'd0, samples_y};
      default: bus_read = 16'd0;
    endcase
  end

  // ---- sequential logic ----------------------------------------------------------
  always_ff @(posedge clk) begin
    if (rst) begin
      {cs_s1, cs_s2, cs_s3} <= '0;
      acc <= A_IDLE;
      acc_we <= 1'b0;
      acc_addr <= '0;
      acc_wdata <= '0;
      acc_wait <= '0;
      bus_ardy <= 1'b0;
      bus_rdata <= '0;
      irq_en <= 1'b0;
      mode_trace <= 1'b0;
      odd_start <= 1'b0;
      width <= '0;
      height <= '0;
      lobe <= '0;
      step_log2 <= '0;
      m_dd <= '0;
      m_xy <= '0;
      sh_dd <= '0;
      sh_xy <= '0;
      busy <= 1'b0;
      {st_done, err_cfg, err_write, err_read} <= '0;
      in_count <= '0;
      in_rd <= '0;
      in_wr <= '0;
      out_count <= '0;
      out_rd <= '0;
      out_wr <= '0;
      out_half <= 1'b0;
      wr_row <= 11'd1;
      wr_x <= '0;
      wr_bank <= BW'(1);
      wr_sum <= '0;
      cst <= C_END;
      c_i <= '0;
      c_y <= '0;
      c_bank <= '0;
      c_x <= '0;
      {q_issue, q_out, q_row0, q_col0, s1v, s2v, s3v, s4v, s5v} <= '0;
      q_bank <= '0;
    end else begin
      {cs_s3, cs_s2, cs_s1} <= {cs_s2, cs_s1, bus_cs};

      // Bus accesses.
      unique case (acc)
        A_IDLE:
        if (cs_rise) begin
          acc <= A_WAIT;
          acc_we <= bus_we;
          acc_addr <= bus_addr;
          acc_wdata <= bus_wdata;
          acc_wait <= '0;
        end
        A_WAIT:
        if (a_finish) begin
          acc <= A_ACK;
          bus_ardy <= 1'b1;
          if (!acc_we) begin
            bus_rdata <= (a_out && out_empty) ? 16'd0 : bus_read;
            if (a_out && out_empty) err_read <= 1'b1;
          end
          if (a_in && !(busy && !in_full)) err_write <= 1'b1;
          if (acc_we) begin
            unique case (acc_addr)
              R_CTRL: begin
                irq_en <= acc_wdata[1];
                if (!busy) begin
                  mode_trace <= acc_wdata[2];
                  odd_start <= acc_wdata[4];
                end
              end
              R_STATUS: begin
                if (acc_wdata[1]) st_done <= 1'b0;
                if (acc_wdata[2]) err_cfg <= 1'b0;
                if (acc_wdata[3]) err_write <= 1'b0;
                if (acc_wdata[4]) err_read <= 1'b0;
              end
              R_WIDTH: if (!busy) width <= acc_wdata[9:0];
              R_HEIGHT: if (!busy) height <= acc_wdata[9:0];
              R_LOBE: if (!busy) lobe <= acc_wdata[5:0];
              R_STEP: if (!busy) step_log2 <= acc_wdata[1:0];
              R_M_LO: if (!busy) m_dd[15:0] <= acc_wdata;
              R_M_HI: if (!busy) m_dd[30:16] <= acc_wdata[14:0];
              R_MXY_LO: if (!busy) m_xy[15:0] <= acc_wdata;
              R_MXY_HI: if (!busy) m_xy[30:16] <= acc_wdata[14:0];
              R_SHIFTS:
              if (!busy) begin
                sh_dd <= acc_wdata[5:0];
                sh_xy <= acc_wdata[13:8];
              end
              default: ;
            endcase
          end
        end else begin
          acc_wait <= acc_wait + 1'b1;
        end
        default:  // A_ACK: until the strobe goes
        if (!cs_s2) begin
          acc <= A_IDLE;
          bus_ardy <= 1'b0;
        end
      endcase

      // Input FIFO.
      if (in_push) begin
        in_q[in_wr] <= acc_wdata;
        in_wr <= in_wr + 1'b1;
      end
      if (in_pop) in_rd <= in_rd + 1'b1;
      in_count <= in_count + IW'(in_push) - IW'(in_pop);

      // Output FIFO.
      if (out_push) begin
        out_q[out_wr] <= s5_out;
        out_wr <= out_wr + 1'b1;
      end
      if (out_pop_half) out_half <= !out_half;
      if (out_pop) out_rd <= out_rd + 1'b1;
      out_count <= out_count + OW'(out_push) - OW'(out_pop);

      // Integral writer: one pixel per clock.
      if (wr_go) begin
        lb[wr_bank][wr_x+1] <= wr_ii;
        prev_row[wr_x+1] <= wr_ii;
        if (wr_last) begin
          wr_x <= '0;
          wr_sum <= '0;
          wr_row <= wr_row + 1'b1;
          wr_bank <= 32'(wr_bank) == NB - 1 ? '0 : wr_bank + 1'b1;
        end else begin
          wr_x <= wr_x + 1'b1;
          wr_sum <= wr_rowsum;
        end
      end

      // Compute: wait for the sample row's rows, stream its columns.
      unique case (cst)
        C_WAIT: if (busy && rows_ready) cst <= C_RUN;
        C_RUN:
        if (issue && c_last) begin
          if (c_i == last_row) begin
            cst <= C_END;
          end else begin
            cst <= C_WAIT;
            c_i <= c_i + 1'b1;
            c_y <= c_y + 11'(step);
            c_bank <= 9'(c_bank) + 9'(step) >= 9'(NB) ? BW'(9'(c_bank) + 9'(step) - 9'(NB)) :
                      c_bank + BW'(step);
          end
          c_x <= '0;
        end else if (issue) begin
          c_x <= c_x + 1'b1;
        end
        default: ;
      endcase
      if (adv) begin
        for (int b = 0; b < NB; ++b) lb_q[b] <= lb[b][c_x];
        q_issue <= issue;
        q_out <= issue && centre_out;
        q_bank <= c_bank;
        q_row0 <= row0;
        q_col0 <= c_x == '0;
      end
      if (adv && q_issue) begin
        for (int k = HD - 1; k > 0; --k) begin
          hist_a[k] <= hist_a[k-1];
          hist_b[k] <= hist_b[k-1];
          hist_c[k] <= hist_c[k-1];
          hist_d[k] <= hist_d[k-1];
          hist_e[k] <= hist_e[k-1];
        end
        hist_a[0] <= v_a;
        hist_b[0] <= v_b;
        hist_c[0] <= v_c;
        hist_d[0] <= v_d;
        hist_e[0] <= v_e;
      end
      if (adv) begin
        s1v <= q_issue && q_out;
        s2v <= s1v;
        s3v <= s2v;
        s4v <= s3v;
        s5v <= s4v;
        s2_xx <= raw_xx;
        s2_yy <= raw_yy;
        s2_xy <= raw_xy;
        s3_xx <= s2_xx * $signed({33'd0, m_dd});
        s3_yy <= s2_yy * $signed({33'd0, m_dd});
        s3_xy <= s2_xy * $signed({33'd0, m_xy});
        s4_xx <= d_xx;
        s4_yy <= d_yy;
        s4_xy <= d_xy;
        s5_out <= mode_trace ? trace : det;
      end

      // Start, end, abort.
      if (start) begin
        if (cfg_ok) begin
          busy <= 1'b1;
          st_done <= 1'b0;
          wr_row <= 11'd1;
          wr_x <= '0;
          wr_bank <= BW'(1);
          wr_sum <= '0;
          c_i <= '0;
          c_y <= lo << step_log2;
          c_bank <= BW'((lo << step_log2) - 11'(fr));
          c_x <= '0;
          cst <= (samples_x == 11'd0 || samples_y == 11'd0) ? C_END : C_WAIT;
        end else begin
          err_cfg <= 1'b1;
        end
      end
      if (job_end) begin
        busy <= 1'b0;
        st_done <= 1'b1;
      end
      if (abort) begin
        busy <= 1'b0;
        cst <= C_END;
        in_count <= '0;
        in_rd <= '0;
        in_wr <= '0;
        out_count <= '0;
        out_rd <= '0;
        out_wr <= '0;
        out_half <= 1'b0;
        {q_issue, q_out, s1v, s2v, s3v, s4v, s5v} <= '0;
      end
    end
  end

  assign irq = irq_en && (st_done || err_cfg || err_write || err_read);

  // Quiet: the synchroniser has settled, no access is in progress, and the
  // datapath can make no step (idle, or the writer waits for input and the
  // compute for rows, with nothing in the pipeline).
  wire sync_settled = cs_s1 == bus_cs && cs_s2 == cs_s1 && cs_s3 == cs_s2;
  wire acc_still = acc == A_IDLE || (acc == A_ACK && cs_s2);
  wire wr_still = !wr_go;
  wire cmp_waits = cst == C_WAIT && busy && rows_ready;
  wire cmp_still = (!adv && !cmp_waits) ||
                   (cst != C_RUN && !cmp_waits && !q_issue && !s1v && !s2v && !s3v && !s4v &&
                    !s5v);
  assign quiet = sync_settled && acc_still && (!busy || (wr_still && cmp_still && !job_end));
endmodule
