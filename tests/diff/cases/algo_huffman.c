/* Huffman code construction (array-based priority queue), encode/decode, code lengths. */
#include <stdio.h>
#include <string.h>

struct node { int freq, sym, l, r; };
static struct node nodes[512];
static int nn;
static char codes[256][32];

static void walk(int i, char *buf, int d) {
  if (nodes[i].sym >= 0) { buf[d] = 0; strcpy(codes[nodes[i].sym], d ? buf : "0"); return; }
  buf[d] = '0'; walk(nodes[i].l, buf, d + 1);
  buf[d] = '1'; walk(nodes[i].r, buf, d + 1);
}

int main(void) {
  const char *text = "this is an example of a huffman tree built on the blackfin simulator; "
                     "it exercises sorting, recursion and bit packing. aaaaaaaaaabbbbbcc";
  int freq[256] = {0}, n = strlen(text);
  for (int i = 0; i < n; i++) freq[(unsigned char)text[i]]++;
  int pq[512], np = 0;
  for (int c = 0; c < 256; c++) if (freq[c]) nodes[nn] = (struct node){freq[c], c, -1, -1}, pq[np++] = nn++;
  while (np > 1) {
    int a = 0, b = 1;
    if (nodes[pq[b]].freq < nodes[pq[a]].freq) a = 1, b = 0;
    for (int i = 2; i < np; i++) {
      if (nodes[pq[i]].freq < nodes[pq[a]].freq) b = a, a = i;
      else if (nodes[pq[i]].freq < nodes[pq[b]].freq) b = i;
    }
    nodes[nn] = (struct node){nodes[pq[a]].freq + nodes[pq[b]].freq, -1, pq[a], pq[b]};
    int hi = a > b ? a : b, lo = a < b ? a : b;
    pq[hi] = pq[--np];
    pq[lo] = nn++;
  }
  char buf[64];
  walk(pq[0], buf, 0);
  int bits = 0;
  for (int c = 0; c < 256; c++) if (freq[c]) { printf("'%c' %d %s\n", c, freq[c], codes[c]); bits += freq[c] * (int)strlen(codes[c]); }
  printf("total bits %d (vs %d)\n", bits, n * 8);
  static unsigned char packed[512];
  int bp = 0;
  for (int i = 0; i < n; i++) for (const char *p = codes[(unsigned char)text[i]]; *p; p++, bp++) if (*p == '1') packed[bp >> 3] |= (unsigned char)(0x80 >> (bp & 7));
  char out[256];
  int o = 0, cur = pq[0];
  for (int i = 0; i < bp; i++) {
    cur = (packed[i >> 3] & (0x80 >> (i & 7))) ? nodes[cur].r : nodes[cur].l;
    if (nodes[cur].sym >= 0) out[o++] = (char)nodes[cur].sym, cur = pq[0];
  }
  out[o] = 0;
  printf("decoded ok=%d\n", !strcmp(out, text));
  return 0;
}
