export * from './bezier/index';
export * from './easing/index';
export * from './timing/index';
export * from './tween/index';
