// Vite build of the operator panel. `npm run build` writes web_client/dist, which `marops serve` serves on its HTTP port.
// `npm run dev` serves the sources with hot reload and proxies the WebSocket to a running `marops serve` on :8080
// (override with MAROPS_URL=http://127.0.0.1:PORT). The server refuses pages of other origins (docs/protocol.md,
// "Browser origins and Host"): start it with `marops serve --allow-origin http://localhost:5173` for the dev server;
// the proxy rewrites Host to the server's own (changeOrigin).
import { defineConfig } from 'vite';

const server_url = process.env.MAROPS_URL || 'http://127.0.0.1:8080';

export default defineConfig({
  base: './',
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    sourcemap: false,
    chunkSizeWarningLimit: 1200,
  },
  server: {
    proxy: {
      '/ws': { target: server_url, ws: true, changeOrigin: true },
      '/healthz': { target: server_url, changeOrigin: true },
    },
  },
});
