import type { Browser } from 'playwright-core';
export const chromiumPath: string;
export const chromiumArgs: readonly string[];
export const installCommand: string;
export function launch(): Promise<Browser>;
export const blankDocument: string;
