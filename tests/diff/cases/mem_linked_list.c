/* Singly linked list: build, reverse, merge sort, remove, free. */
#include <stdio.h>
#include <stdlib.h>

struct node {
  int v;
  struct node *next;
};

static struct node *push(struct node *h, int v) {
  struct node *n = malloc(sizeof *n);
  n->v = v;
  n->next = h;
  return n;
}

static struct node *merge(struct node *a, struct node *b) {
  struct node head, *t = &head;
  while (a && b) {
    if (a->v <= b->v) t->next = a, a = a->next;
    else t->next = b, b = b->next;
    t = t->next;
  }
  t->next = a ? a : b;
  return head.next;
}

static struct node *msort(struct node *h) {
  if (!h || !h->next) return h;
  struct node *slow = h, *fast = h->next;
  while (fast && fast->next) slow = slow->next, fast = fast->next->next;
  struct node *b = slow->next;
  slow->next = NULL;
  return merge(msort(h), msort(b));
}

static void print(const char *tag, struct node *h) {
  printf("%s:", tag);
  for (; h; h = h->next) printf(" %d", h->v);
  printf("\n");
}

int main(void) {
  struct node *h = NULL;
  unsigned s = 7;
  for (int i = 0; i < 30; i++) {
    s = s * 69069 + 1;
    h = push(h, (int)(s >> 24) - 128);
  }
  print("orig", h);
  struct node *r = NULL;
  while (h) {
    struct node *n = h->next;
    h->next = r;
    r = h;
    h = n;
  }
  print("rev", r);
  r = msort(r);
  print("sorted", r);
  struct node **pp = &r;
  while (*pp) {
    if ((*pp)->v & 1) {
      struct node *d = *pp;
      *pp = d->next;
      free(d);
    } else pp = &(*pp)->next;
  }
  print("even", r);
  while (r) {
    struct node *n = r->next;
    free(r);
    r = n;
  }
  return 0;
}
