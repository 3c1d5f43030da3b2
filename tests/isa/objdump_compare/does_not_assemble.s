/* Not Blackfin assembly: objdump_compare must fail on it (CTest
   isa_objdump_compare_unassembled), not skip it. */
	.text
	R0 = frobnicate (R1);
