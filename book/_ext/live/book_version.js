// The book's version of a notebook against the reader's saved copy (book/_ext/live/lite.py).
// JupyterLite keeps a notebook the reader has saved in the browser (IndexedDB, through
// localforage: database "JupyterLite Storage - <lite root path>", store "files", the file's
// path as key, its contents model as value) and opens that copy from then on, whatever the
// book serves. Each served notebook carries its version in its metadata (book_version) and
// in book-versions.json. Where the saved copy of the notebook opened here is of another
// version, this says so and offers the book's version: the reader's copy is renamed to
// "<name> (your copy).ipynb", and the page reloads on the book's version.
"use strict";
(() => {
  const path = new URLSearchParams(location.search).get("path");
  const root = new URL("./", document.currentScript.src); // the _lite/ folder, beside this script
  const STORE = "files";
  if (!path) return;

  const done = (request) => new Promise((resolve, reject) => {
    request.onsuccess = () => resolve(request.result);
    request.onerror = () => reject(request.error);
  });

  async function storage() {
    // JupyterLite's own database, or null: never create it where it is not there yet
    const open = indexedDB.open(`JupyterLite Storage - ${root.pathname}`);
    open.onupgradeneeded = () => open.transaction.abort();
    try {
      const db = await done(open);
      if (db.objectStoreNames.contains(STORE)) return db;
      db.close();
    } catch (error) {
      // no saved files in this browser
    }
    return null;
  }

  const files = (db, mode) => db.transaction(STORE, mode).objectStore(STORE);

  async function freeName(db) {
    const stem = path.replace(/\.ipynb$/, "");
    for (let i = 1; ; i += 1) {
      const name = `${stem} (your copy${i > 1 ? ` ${i}` : ""}).ipynb`;
      if ((await done(files(db, "readonly").get(name))) === undefined) return name;
    }
  }

  async function keepCopy(db, saved, name) {
    const store = files(db, "readwrite");
    const moved = new Promise((resolve, reject) => {
      store.transaction.oncomplete = resolve;
      store.transaction.onerror = () => reject(store.transaction.error);
    });
    store.put({ ...saved, name: name.split("/").pop(), path: name }, name);
    store.delete(path);
    await moved;
  }

  function notice(db, saved, name) {
    const box = document.createElement("div");
    box.className = "book-version-notice";
    box.setAttribute("role", "alert");
    box.style.cssText = "position:fixed;left:0;right:0;bottom:0;z-index:10000;padding:.75em 1em;" +
      "background:#fff3cd;color:#000;border-top:2px solid #b58100;font:15px/1.4 sans-serif";
    const text = document.createElement("p");
    text.style.margin = "0 0 .5em";
    text.textContent = "The book has a newer version of this notebook than the copy you " +
      "saved in this browser, which is what you see here.";
    const open = document.createElement("button");
    open.type = "button";
    open.dataset.bookVersion = "open";
    open.textContent = `Open the book's version (your copy is kept, as “${name}”)`;
    const stay = document.createElement("button");
    stay.type = "button";
    stay.textContent = "Keep working on my copy";
    stay.style.marginLeft = ".5em";
    open.addEventListener("click", async () => {
      open.disabled = stay.disabled = true;
      try {
        await keepCopy(db, saved, name);
        location.reload();
      } catch (error) {
        text.textContent = `Your copy could not be renamed (${error}); it is unchanged.`;
      }
    });
    stay.addEventListener("click", () => box.remove());
    box.append(text, open, stay);
    document.body.append(box);
  }

  (async () => {
    const response = await fetch(new URL("book-versions.json", root), { cache: "no-cache" });
    const served = (await response.json())[path];
    if (!served) return; // not one of the book's notebooks
    const db = await storage();
    const saved = db && (await done(files(db, "readonly").get(path)));
    if (!saved || saved.type !== "notebook") return; // the reader has saved no copy
    const mine = saved.content && saved.content.metadata && saved.content.metadata.book_version;
    if (mine !== served) notice(db, saved, await freeName(db));
  })().catch((error) => console.warn("book version check:", error));
})();
