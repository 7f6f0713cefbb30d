/** The served build: its address, its directory, and a function that stops and deletes it. */
export interface ServedPlayground {
  readonly url: string;
  readonly dir: string;
  close(): Promise<void>;
}
/** Builds the playground with Vite into a temporary directory and serves it on 127.0.0.1. */
export function buildAndServe(): Promise<ServedPlayground>;
