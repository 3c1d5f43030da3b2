/* Binary search tree with insert/delete/traversal and height. */
#include <stdio.h>
#include <stdlib.h>

struct t {
  int k;
  struct t *l, *r;
};

static struct t *ins(struct t *n, int k) {
  if (!n) {
    n = calloc(1, sizeof *n);
    n->k = k;
    return n;
  }
  if (k < n->k) n->l = ins(n->l, k);
  else if (k > n->k) n->r = ins(n->r, k);
  return n;
}

static struct t *del(struct t *n, int k) {
  if (!n) return NULL;
  if (k < n->k) n->l = del(n->l, k);
  else if (k > n->k) n->r = del(n->r, k);
  else {
    if (!n->l || !n->r) {
      struct t *c = n->l ? n->l : n->r;
      free(n);
      return c;
    }
    struct t *m = n->r;
    while (m->l) m = m->l;
    n->k = m->k;
    n->r = del(n->r, m->k);
  }
  return n;
}

static int height(struct t *n) {
  if (!n) return 0;
  int a = height(n->l), b = height(n->r);
  return 1 + (a > b ? a : b);
}

static void inorder(struct t *n) {
  if (!n) return;
  inorder(n->l);
  printf(" %d", n->k);
  inorder(n->r);
}

int main(void) {
  struct t *root = NULL;
  unsigned s = 99;
  for (int i = 0; i < 100; i++) {
    s = s * 1664525u + 1013904223u;
    root = ins(root, (int)(s % 500));
  }
  printf("h=%d\n", height(root));
  inorder(root);
  printf("\n");
  for (int k = 0; k < 500; k += 3) root = del(root, k);
  printf("h=%d\n", height(root));
  inorder(root);
  printf("\n");
  return 0;
}
