/* Event handlers the event vector table points at (boot.c fills EVT2-15):
 * each saves the state C code may change, calls the C side (irq.c) and
 * returns with the instruction of its event class (RTN, RTX, RTI). In L1
 * instruction SRAM; the C side is in SDRAM, so the calls are indirect
 * (CALL reaches +-16 MB). Handlers do not re-enable nesting: an interrupt
 * runs to its end with the higher levels latched. */

/* Everything the C ABI lets a callee clobber, plus the hardware-loop,
 * DAG and accumulator state an interrupted loop or DSP kernel needs; the
 * C code then runs with L0-L3 = 0 as the ABI requires. */
	.macro RT_SAVE
	[--SP] = (R7:0, P5:0);
	[--SP] = ASTAT;
	[--SP] = RETS;
	[--SP] = I0; [--SP] = I1; [--SP] = I2; [--SP] = I3;
	[--SP] = M0; [--SP] = M1; [--SP] = M2; [--SP] = M3;
	[--SP] = B0; [--SP] = B1; [--SP] = B2; [--SP] = B3;
	[--SP] = L0; [--SP] = L1; [--SP] = L2; [--SP] = L3;
	[--SP] = LC0; [--SP] = LT0; [--SP] = LB0;
	[--SP] = LC1; [--SP] = LT1; [--SP] = LB1;
	[--SP] = A0.X; [--SP] = A0.W; [--SP] = A1.X; [--SP] = A1.W;
	L0 = 0; L1 = 0; L2 = 0; L3 = 0;
	.endm

	.macro RT_RESTORE
	A1.W = [SP++]; A1.X = [SP++]; A0.W = [SP++]; A0.X = [SP++];
	LB1 = [SP++]; LT1 = [SP++]; LC1 = [SP++];
	LB0 = [SP++]; LT0 = [SP++]; LC0 = [SP++];
	L3 = [SP++]; L2 = [SP++]; L1 = [SP++]; L0 = [SP++];
	B3 = [SP++]; B2 = [SP++]; B1 = [SP++]; B0 = [SP++];
	M3 = [SP++]; M2 = [SP++]; M1 = [SP++]; M0 = [SP++];
	I3 = [SP++]; I2 = [SP++]; I1 = [SP++]; I0 = [SP++];
	RETS = [SP++];
	ASTAT = [SP++];
	(R7:0, P5:0) = [SP++];
	.endm

	.macro RT_CALL fn
	P0.L = \fn;
	P0.H = \fn;
	SP += -12;
	CALL (P0);
	SP += 12;
	.endm

	.section .l1.text.vectors, "ax", @progbits
	.align 4

/* NMI (EVT2): rt_nmi_entry(RETN) */
	.global __rt_evt2
	.type __rt_evt2, STT_FUNC
__rt_evt2:
	RT_SAVE
	R0 = RETN;
	RT_CALL _rt_nmi_entry
	RT_RESTORE
	RTN;
	.size __rt_evt2, .-__rt_evt2

/* Exception (EVT3): rt_exception_entry(SEQSTAT, RETX) */
	.global __rt_evt3
	.type __rt_evt3, STT_FUNC
__rt_evt3:
	RT_SAVE
	R0 = SEQSTAT;
	R1 = RETX;
	RT_CALL _rt_exception_entry
	RT_RESTORE
	RTX;
	.size __rt_evt3, .-__rt_evt3

/* Hardware error (EVT5): rt_hwerror_entry(SEQSTAT, RETI) */
	.global __rt_evt5
	.type __rt_evt5, STT_FUNC
__rt_evt5:
	RT_SAVE
	R0 = SEQSTAT;
	R1 = RETI;
	RT_CALL _rt_hwerror_entry
	RT_RESTORE
	RTI;
	.size __rt_evt5, .-__rt_evt5

/* Core timer (EVT6) and IVG7-14: rt_event_dispatch(level) */
	.macro RT_IVG_ENTRY lvl
	.global __rt_evt\lvl
	.type __rt_evt\lvl, STT_FUNC
__rt_evt\lvl:
	RT_SAVE
	R0 = \lvl;
	RT_CALL _rt_event_dispatch
	RT_RESTORE
	RTI;
	.size __rt_evt\lvl, .-__rt_evt\lvl
	.endm

	RT_IVG_ENTRY 6
	RT_IVG_ENTRY 7
	RT_IVG_ENTRY 8
	RT_IVG_ENTRY 9
	RT_IVG_ENTRY 10
	RT_IVG_ENTRY 11
	RT_IVG_ENTRY 12
	RT_IVG_ENTRY 13
	RT_IVG_ENTRY 14
