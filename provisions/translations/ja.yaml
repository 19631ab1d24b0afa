# Japanese titles of the shipped editions, shown by `--lang ja` (report, summary, nomogram, web
# page). A presentation catalogue, not verdict data: no edition file changes, no trace hashes this
# file, and `runsafe derive` regenerates the edition files byte for byte without it. An edition
# without an entry shows its English title marked "（和訳なし）" (runsafe/messages.hpp).
#
# Sources. No Japanese title of either RTRI standard or of these editions was found in the
# project's sources (no page of either standard was available: docs/sources.md), so every title
# here is runsafe's own translation and is shown labelled "（runsafe による訳）". The terms follow
# the Japanese literature (限界SI線, SI, PV: J-STAGE abstract, Proc. JSCE Earthquake Eng. Symp.
# vol. 29, p. 588, 2005, https://www.jstage.jst.go.jp/article/proee2005a/29/0/29_0_588/_article/-char/ja).
# "変位制限" (Displacement Limits) and "耐震設計" (Seismic Design) translate the standards' English
# names; they are not quoted titles.
# An entry whose source is not runsafe's own names that source (a published title), and is then
# shown without the label.
schema: runsafe-translations/1
language: ja
editions:
  rtri-1999-si-sinusoid:
    title: "正弦波による限界SI（旧手法の再構成、設計標準の原典の曲線ではない）"
    source: "runsafe's own translation of the edition's English title"
  rtri-1999-si-sinusoid-japanese-type:
    title: "多体車両モデル、日本型車両（vehicles/shinkansen-200-type.yaml：公表された挙動に合わせて較正した値で、メーカーのデータではない。公表された脱線の目安（約 0.7 Hz 以上かつ 10 cm 以上）を満たさず、0.77〜1.5 Hz では 2.8〜9.3 cm の振幅で 25 mm の浮き上がりに達する）で再構成した正弦波による限界SI：限界正弦波はモデルから求めた値で、設計標準の原典の曲線ではない"
    source: "runsafe's own translation of the edition's English title"
  rtri-1999-si-sinusoid-multibody:
    title: "多体車両モデルで再構成した正弦波による限界SI：限界正弦波はモデルから求めた値で、設計標準の原典の曲線ではない"
    source: "runsafe's own translation of the edition's English title"
  rtri-2006-pv-alternative:
    title: "runsafe が導出した代替指標 PV_L：剛体ロッキング車両、地震動セット paper11（設計標準の原典値ではない）"
    source: "runsafe's own translation of the edition's English title"
  rtri-2006-pv-alternative-multibody:
    title: "runsafe が導出した代替指標 PV_L：多体車両（Manchester coach）、地震動セット paper11（設計標準の原典値ではない）"
    source: "runsafe's own translation of the edition's English title"
  rtri-2006-pv-relative:
    title: "runsafe が導出した代替指標 PV_L（構造物の相対速度）：剛体ロッキング車両、地震動セット paper11（設計標準の原典値ではない）"
    source: "runsafe's own translation of the edition's English title"
  rtri-2006-pv-relative-multibody:
    title: "runsafe が導出した代替指標 PV_L（構造物の相対速度）：多体車両（Manchester coach）、地震動セット paper11（設計標準の原典値ではない）"
    source: "runsafe's own translation of the edition's English title"
  rtri-2006-si-design-multibody:
    title: "限界SI_L の設計曲線（包絡線の下の滑らかな曲線；2006年 変位制限の方法）：runsafe が多体車両（Manchester coach）と地震動セット paper11 で導出（設計標準の原典の曲線ではない）"
    source: "runsafe's own translation of the edition's English title"
  rtri-2006-si-envelope:
    title: "限界SI_L の包絡線（2006年 変位制限の方法）：runsafe が剛体ロッキング車両と地震動セット paper11 で導出（設計標準の原典の曲線ではない）"
    source: "runsafe's own translation of the edition's English title"
  rtri-2006-si-envelope-multibody:
    title: "限界SI_L の包絡線（2006年 変位制限の方法）：runsafe が多体車両（Manchester coach）と地震動セット paper11 で導出（設計標準の原典の曲線ではない）"
    source: "runsafe's own translation of the edition's English title"
  rtri-2006-pv-alternative-japanese-type:
    title: "runsafe が導出した代替指標 PV_L：多体車両、日本型車両（vehicles/shinkansen-200-type.yaml：公表された挙動に合わせて較正した値で、メーカーのデータではない。公表された脱線の目安（約 0.7 Hz 以上かつ 10 cm 以上）を満たさず、0.77〜1.5 Hz では 2.8〜9.3 cm の振幅で 25 mm の浮き上がりに達する）、地震動セット paper11（設計標準の原典値ではない）"
    source: "runsafe's own translation of the edition's English title"
  rtri-2006-pv-relative-japanese-type:
    title: "runsafe が導出した代替指標 PV_L（構造物の相対速度）：多体車両、日本型車両（vehicles/shinkansen-200-type.yaml：公表された挙動に合わせて較正した値で、メーカーのデータではない。公表された脱線の目安（約 0.7 Hz 以上かつ 10 cm 以上）を満たさず、0.77〜1.5 Hz では 2.8〜9.3 cm の振幅で 25 mm の浮き上がりに達する）、地震動セット paper11（設計標準の原典値ではない）"
    source: "runsafe's own translation of the edition's English title"
  rtri-2006-si-design-japanese-type:
    title: "限界SI_L の設計曲線（包絡線の下の滑らかな曲線；2006年 変位制限の方法）：runsafe が多体車両、日本型車両（vehicles/shinkansen-200-type.yaml：公表された挙動に合わせて較正した値で、メーカーのデータではない。公表された脱線の目安（約 0.7 Hz 以上かつ 10 cm 以上）を満たさず、0.77〜1.5 Hz では 2.8〜9.3 cm の振幅で 25 mm の浮き上がりに達する）と地震動セット paper11 で導出（設計標準の原典の曲線ではない）"
    source: "runsafe's own translation of the edition's English title"
  rtri-2006-si-envelope-japanese-type:
    title: "限界SI_L の包絡線（2006年 変位制限の方法）：runsafe が多体車両、日本型車両（vehicles/shinkansen-200-type.yaml：公表された挙動に合わせて較正した値で、メーカーのデータではない。公表された脱線の目安（約 0.7 Hz 以上かつ 10 cm 以上）を満たさず、0.77〜1.5 Hz では 2.8〜9.3 cm の振幅で 25 mm の浮き上がりに達する）と地震動セット paper11 で導出（設計標準の原典の曲線ではない）"
    source: "runsafe's own translation of the edition's English title"
