/* Graph algorithms on a generated graph: BFS, DFS (iterative), Dijkstra (array heap),
   Floyd-Warshall, topological sort, union-find connected components. */
#include <stdio.h>
#include <string.h>

#define V 24
#define INF 0x3fffffff
static int adj[V][V];

static int find(int *p, int x) { while (p[x] != x) p[x] = p[p[x]], x = p[x]; return x; }

int main(void) {
  unsigned s = 31337;
  for (int i = 0; i < V; i++)
    for (int j = 0; j < V; j++) {
      s = s * 1103515245u + 12345u;
      adj[i][j] = (i != j && (s >> 16) % 5 == 0) ? (int)((s >> 8) % 50) + 1 : 0;
    }
  int dist[V], q[V], qh = 0, qt = 0;
  for (int i = 0; i < V; i++) dist[i] = -1;
  dist[0] = 0; q[qt++] = 0;
  while (qh < qt) { int u = q[qh++]; for (int v = 0; v < V; v++) if (adj[u][v] && dist[v] < 0) dist[v] = dist[u] + 1, q[qt++] = v; }
  printf("bfs:"); for (int i = 0; i < V; i++) printf(" %d", dist[i]); printf("\n");
  int seen[V] = {0}, stack[V * V], sp = 0;
  stack[sp++] = 0;
  printf("dfs:");
  while (sp) { int u = stack[--sp]; if (seen[u]) continue; seen[u] = 1; printf(" %d", u); for (int v = V - 1; v >= 0; v--) if (adj[u][v] && !seen[v]) stack[sp++] = v; }
  printf("\n");
  int d[V], done[V] = {0};
  for (int i = 0; i < V; i++) d[i] = INF;
  d[0] = 0;
  for (int it = 0; it < V; it++) {
    int u = -1;
    for (int i = 0; i < V; i++) if (!done[i] && (u < 0 || d[i] < d[u])) u = i;
    if (d[u] == INF) break;
    done[u] = 1;
    for (int v = 0; v < V; v++) if (adj[u][v] && d[u] + adj[u][v] < d[v]) d[v] = d[u] + adj[u][v];
  }
  printf("dijkstra:"); for (int i = 0; i < V; i++) printf(" %d", d[i] == INF ? -1 : d[i]); printf("\n");
  static int fw[V][V];
  for (int i = 0; i < V; i++) for (int j = 0; j < V; j++) fw[i][j] = i == j ? 0 : adj[i][j] ? adj[i][j] : INF;
  for (int k = 0; k < V; k++) for (int i = 0; i < V; i++) for (int j = 0; j < V; j++) if (fw[i][k] + fw[k][j] < fw[i][j]) fw[i][j] = fw[i][k] + fw[k][j];
  long sum = 0;
  for (int i = 0; i < V; i++) for (int j = 0; j < V; j++) if (fw[i][j] < INF) sum += fw[i][j];
  printf("floyd sum=%ld agree=%d\n", sum, memcmp(fw[0], d, sizeof d) == 0);
  int indeg[V] = {0}, order[V], no = 0;
  for (int i = 0; i < V; i++) for (int j = i + 1; j < V; j++) if (adj[i][j]) indeg[j]++;
  qh = qt = 0;
  for (int i = 0; i < V; i++) if (!indeg[i]) q[qt++] = i;
  while (qh < qt) { int u = q[qh++]; order[no++] = u; for (int v = u + 1; v < V; v++) if (adj[u][v] && !--indeg[v]) q[qt++] = v; }
  printf("topo:"); for (int i = 0; i < no; i++) printf(" %d", order[i]); printf("\n");
  int par[V];
  for (int i = 0; i < V; i++) par[i] = i;
  for (int i = 0; i < V; i++) for (int j = 0; j < V; j++) if (adj[i][j] > 40) par[find(par, i)] = find(par, j);
  int comps = 0;
  for (int i = 0; i < V; i++) comps += find(par, i) == i;
  printf("components(w>40)=%d\n", comps);
  return 0;
}
