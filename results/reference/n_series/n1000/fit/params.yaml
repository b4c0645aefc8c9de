format: anisogran-model-parameters
format_version: 1
tool: fit
tool_version: 0.1.0
command_line: build/bin/fit --compression results/n1000/mean/compress/w3/unloading.h5
  --moduli results/n1000/r1/path/w3/nu0.691.h5 results/n1000/r1/path/w3/nu0.706.h5
  results/n1000/r1/path/w3/nu0.75.h5 results/n1000/r1/path/w3/nu0.781.h5 results/n1000/r1/path/w3/nu0.812.h5
  results/n1000/r2/path/w3/nu0.691.h5 results/n1000/r2/path/w3/nu0.706.h5 results/n1000/r2/path/w3/nu0.75.h5
  results/n1000/r2/path/w3/nu0.781.h5 results/n1000/r2/path/w3/nu0.812.h5 results/n1000/r3/path/w3/nu0.691.h5
  results/n1000/r3/path/w3/nu0.706.h5 results/n1000/r3/path/w3/nu0.75.h5 results/n1000/r3/path/w3/nu0.781.h5
  results/n1000/r3/path/w3/nu0.812.h5 results/n1000/r4/path/w3/nu0.691.h5 results/n1000/r4/path/w3/nu0.706.h5
  results/n1000/r4/path/w3/nu0.75.h5 results/n1000/r4/path/w3/nu0.781.h5 results/n1000/r4/path/w3/nu0.812.h5
  --shear results/n1000/r1/shear/w3/nu0.691/series.h5 results/n1000/r1/shear/w3/nu0.706/series.h5
  results/n1000/r1/shear/w3/nu0.75/series.h5 results/n1000/r1/shear/w3/nu0.781/series.h5
  results/n1000/r1/shear/w3/nu0.812/series.h5 results/n1000/r2/shear/w3/nu0.691/series.h5
  results/n1000/r2/shear/w3/nu0.706/series.h5 results/n1000/r2/shear/w3/nu0.75/series.h5
  results/n1000/r2/shear/w3/nu0.781/series.h5 results/n1000/r2/shear/w3/nu0.812/series.h5
  results/n1000/r3/shear/w3/nu0.691/series.h5 results/n1000/r3/shear/w3/nu0.706/series.h5
  results/n1000/r3/shear/w3/nu0.75/series.h5 results/n1000/r3/shear/w3/nu0.781/series.h5
  results/n1000/r3/shear/w3/nu0.812/series.h5 results/n1000/r4/shear/w3/nu0.691/series.h5
  results/n1000/r4/shear/w3/nu0.706/series.h5 results/n1000/r4/shear/w3/nu0.75/series.h5
  results/n1000/r4/shear/w3/nu0.781/series.h5 results/n1000/r4/shear/w3/nu0.812/series.h5
  --plateau-strain-from 0.2 --scene config/scenes/paper.yaml --out results/n1000/fit/pooled/params.yaml
  --out-h5 results/n1000/fit/pooled/params.h5 --table results/n1000/fit/pooled/table
created: 2026-12-24 04:11:44+00:00
parent_sha256:
  config/scenes/paper.yaml: d2274005782d74094d1fd92fc8e9964b61bba18487a542d63746b550bf25327a
  results/n1000/mean/compress/w3/unloading.h5: c1957f35c2f9499fbeca14a9abaf99acdd6dfa0fddb10bc26ffb28fea800b6e5
  results/n1000/r1/path/w3/nu0.691.h5: 825ada5d7fec605dc2b50cf8969d1f55af0d88b6d4cf464e9775eee695eb74b8
  results/n1000/r1/path/w3/nu0.706.h5: 17d66a1232bb27f30535a09eb19a96314470336e43844ec5c1bfaabe5d0530bb
  results/n1000/r1/path/w3/nu0.75.h5: a8d484aa666d384ffc25dcb16363454b5cbbabc4ae8bc01761e31b7a53553a8b
  results/n1000/r1/path/w3/nu0.781.h5: 34f52753de64c407aede7cfcef97d7fdb2ef7e2ef9fd5f425292f2b90eea9090
  results/n1000/r1/path/w3/nu0.812.h5: 532abe3058aaf3f1bfea88ccb740195561a50da6f83a429dee7390562dbd1a70
  results/n1000/r1/shear/w3/nu0.691/series.h5: 38abbc0f9cb3d66b1f97442ca5fcf1addbfe16d821c5c681803d8f153439af51
  results/n1000/r1/shear/w3/nu0.706/series.h5: 25f107cf346016a966f369c8095f6fbfdc5c519c0db70e37cdfc4a1ef797c837
  results/n1000/r1/shear/w3/nu0.75/series.h5: 63bb61b910466281821d5b82931fad6732df7ca0768f5c30d7937db39895ec74
  results/n1000/r1/shear/w3/nu0.781/series.h5: 5dd18d147d52ab18d98925c3f560e8e90517409a1fa1351850a51bb6de24231c
  results/n1000/r1/shear/w3/nu0.812/series.h5: a37491ed4edfdd9d69c018e54e07bd5373b1da9815907311127d427c73c216d3
  results/n1000/r2/path/w3/nu0.691.h5: a9ce4f7e019ad03fbe40afedf0ec5b453aa0b80c7ebe9252794f31004016b5df
  results/n1000/r2/path/w3/nu0.706.h5: 95c9c6e3caf4e1cf0750fdecc0c9875d06dbe29ac6ae57caa6d9c93900917d1e
  results/n1000/r2/path/w3/nu0.75.h5: b50cb52ff6ee1a568c141726b614255046e1135d4fcaa677e1823d4d2b2bfec2
  results/n1000/r2/path/w3/nu0.781.h5: a72eb944718c5edc27f9288c315356cd848f45f8280df81ecf5c1c2c089d49ce
  results/n1000/r2/path/w3/nu0.812.h5: d5f804945fd5f59503fdcaeeb201df749bdbe6f5c566875726243554ef325a42
  results/n1000/r2/shear/w3/nu0.691/series.h5: b5d644eab4fb1b8aae38f5d8bde22ab8a857a66c185c3f585ddb1c4f2141f4a9
  results/n1000/r2/shear/w3/nu0.706/series.h5: 07d1de7c5dbfccd3174c234f6de77d526ee1c69ccfd8dc4d8b3b4d528001a152
  results/n1000/r2/shear/w3/nu0.75/series.h5: 7c535fd59f4f3ddf791221c2d28f46c2fe7c5d8c15702c2abde4de91ce67e01c
  results/n1000/r2/shear/w3/nu0.781/series.h5: 80a48a8c5f4287bdfe95f746e4d3b14f7342cbd57572df4044fc2946afada639
  results/n1000/r2/shear/w3/nu0.812/series.h5: faaf7a7baaa1a185183fd83076dc68c3b03dd2d372ab1babb7e1cecc4a0e4e30
  results/n1000/r3/path/w3/nu0.691.h5: e43cedeefc8bc99a83d1ebc4265a2a84fa5d8de25b3128ad747f527bf239cd03
  results/n1000/r3/path/w3/nu0.706.h5: 34d6e2a432a4fb8c0ebe34ff033cff04e5d0cf0f5c93c3b297011529ccff23b4
  results/n1000/r3/path/w3/nu0.75.h5: 1573168ed9ffa1290159d4e53af46d45fc8b7ec6dc14e7f84a7d2d467099ebf1
  results/n1000/r3/path/w3/nu0.781.h5: 6f96c88cb6bd1882995426e08af426bbb1501bca60a8cf990b94beb71e14ae4e
  results/n1000/r3/path/w3/nu0.812.h5: 9f9324d19fb4f25a90c0abd7942f2ed1e8b1867a555dd6f248e953600f8d00d6
  results/n1000/r3/shear/w3/nu0.691/series.h5: 06c2a32d9d3d49f3d4e366daabda778a34deb18a7b6eb03fca7601f090bd4ff9
  results/n1000/r3/shear/w3/nu0.706/series.h5: 7a23e4df04eb5dbf5175d4c77363ccefb36802208b7e2800eead7d36990fde60
  results/n1000/r3/shear/w3/nu0.75/series.h5: a132897a8c39f3739aeb25dfa1a942371567b9f5acbfc87d71b5d500340a3aa0
  results/n1000/r3/shear/w3/nu0.781/series.h5: a9ff367942bddc6701e69ffebfdc7aedaac9654edcc10932b9f398cffac99c4f
  results/n1000/r3/shear/w3/nu0.812/series.h5: 5d8060361a305ebf299c06e386a3bc18705bdc85a556dc969264ad02d0ee6cc3
  results/n1000/r4/path/w3/nu0.691.h5: 372c59655172ace465b4f7d68b4005dcccb96c96dfff7b6b655b690000680bf6
  results/n1000/r4/path/w3/nu0.706.h5: 3b9a4080757c42a79d114ef038aa46c1e5953282f8d275bfd0166b70d3275489
  results/n1000/r4/path/w3/nu0.75.h5: c8a656117e5116b4b774adab0e300569f2a3a553db4470a258a62dff7d2d5215
  results/n1000/r4/path/w3/nu0.781.h5: 5eb5f8709e87e7f94f4010dc5440fca0e5ae7663fb124be78ca3ebaaed8e47b2
  results/n1000/r4/path/w3/nu0.812.h5: c1ce8264d32bcfddf4d35eabc35d9cbfd14f64e178e229b8c8b3ad83d290bed3
  results/n1000/r4/shear/w3/nu0.691/series.h5: ba0adcedd4e1b06cd324bd72e1e37540f4afb7cf9568b08faf7555f0313e1b16
  results/n1000/r4/shear/w3/nu0.706/series.h5: aea17bdd3a5325f7abbbe2e6c31e2e0b780ad1904d8c5e5db5cbe07575b069df
  results/n1000/r4/shear/w3/nu0.75/series.h5: ba3e5bf3c76f3c5aa533dddc5eba49ad5380b0d347d0e51c342aa37b2025c209
  results/n1000/r4/shear/w3/nu0.781/series.h5: 97bd714379cfd67d5c256902121a139eb2812279fdd05ee0b5f13312627f960d
  results/n1000/r4/shear/w3/nu0.812/series.h5: aaa831f6c4449f44eac07c48112372a6eef9e0d3c991aabc8ac61568c1019dce
calibration: paper
model:
  compression:
    nu_c: 0.6639369181189618
    C0: 5.889449540413183
    C1: 8.20933702414137
    alpha: 0.5579238451495565
    phi_c: 0.11803877752606282
    phi_v: 14.575111805812439
    g3: 1.22
  bulk_modulus:
    p0: 0.041399543108862694
    gamma_p: 0.13855459304179235
    nu_c: 0.658
    g3: 1.22
    pressure_exponent: 1
  a_I: 0.9299814258482507
  a_II: 1.060792280600812
  shear_modulus:
    ratio_max: 0.4862570726436226
    fabric_min: 4.16974906757026
    fabric_scale: 1.7764498372603146
    g_I: 151.96358166193414
  shear_evolution:
  - volume_fraction: 0.6910000000000001
    s_dev_max: 0.16504995719285098
    F_dev_max: 0.13900642807419308
    beta_F: 34.97050917628884
  - volume_fraction: 0.7059999999999998
    s_dev_max: 0.16442843273406887
    F_dev_max: 0.12836852222199985
    beta_F: 43.89495238235617
  - volume_fraction: 0.7499999999999999
    s_dev_max: 0.12032109255295254
    F_dev_max: 0.08404664424085666
    beta_F: 59.198220026143495
  - volume_fraction: 0.7809999999999998
    s_dev_max: 0.10761186921380297
    F_dev_max: 0.06848407977034167
    beta_F: 46.64011243492179
  - volume_fraction: 0.8119999999999999
    s_dev_max: 0.10800152498920482
    F_dev_max: 0.05646294504004905
    beta_F: 41.40816018070662
  s_dev_max_vs_nu:
    at_jamming: 0.1925571091283732
    decay: 2.8420788337920726
    nu_c: 0.658
  F_dev_max_vs_nu:
    at_jamming: 0.18241238989178757
    decay: 5.208456605105847
    nu_c: 0.658
  beta_F_vs_nu:
    at_jamming: 41.610692476832526
    decay: -0.602974509263403
    nu_c: 0.658
calibrations:
  paper:
    model:
      compression:
        nu_c: 0.6639369181189618
        C0: 5.889449540413183
        C1: 8.20933702414137
        alpha: 0.5579238451495565
        phi_c: 0.11803877752606282
        phi_v: 14.575111805812439
        g3: 1.22
      bulk_modulus:
        p0: 0.041399543108862694
        gamma_p: 0.13855459304179235
        nu_c: 0.658
        g3: 1.22
        pressure_exponent: 1
      a_I: 0.9299814258482507
      a_II: 1.060792280600812
      shear_modulus:
        ratio_max: 0.4862570726436226
        fabric_min: 4.16974906757026
        fabric_scale: 1.7764498372603146
        g_I: 151.96358166193414
      shear_evolution:
      - volume_fraction: 0.6910000000000001
        s_dev_max: 0.16504995719285098
        F_dev_max: 0.13900642807419308
        beta_F: 34.97050917628884
      - volume_fraction: 0.7059999999999998
        s_dev_max: 0.16442843273406887
        F_dev_max: 0.12836852222199985
        beta_F: 43.89495238235617
      - volume_fraction: 0.7499999999999999
        s_dev_max: 0.12032109255295254
        F_dev_max: 0.08404664424085666
        beta_F: 59.198220026143495
      - volume_fraction: 0.7809999999999998
        s_dev_max: 0.10761186921380297
        F_dev_max: 0.06848407977034167
        beta_F: 46.64011243492179
      - volume_fraction: 0.8119999999999999
        s_dev_max: 0.10800152498920482
        F_dev_max: 0.05646294504004905
        beta_F: 41.40816018070662
      s_dev_max_vs_nu:
        at_jamming: 0.1925571091283732
        decay: 2.8420788337920726
        nu_c: 0.658
      F_dev_max_vs_nu:
        at_jamming: 0.18241238989178757
        decay: 5.208456605105847
        nu_c: 0.658
      beta_F_vs_nu:
        at_jamming: 41.610692476832526
        decay: -0.602974509263403
        nu_c: 0.658
    row_selections:
    - relation: compression branch
      source: results/n1000/mean/compress/w3/unloading.h5
      used: 171
      dropped:
        'not jammed: P* <= 0, C* = 0 or phi_r = 1': 27
        'not in equilibrium: E_kin/E_el > 0.01': 8
    shear_curves:
    - volume_fraction: 0.6910000000000001
      series: 4
      s_dev:
        peak: 0.18775075439047728
        peak_strain: 0.06733271448897608
        plateau: 0.14502941174361886
        plateau_standard_error: 0.0010608369439390384
      F_dev:
        peak: 0.1434191340359226
        peak_strain: 0.06645777481158663
        plateau: 0.1067431475072406
        plateau_standard_error: 0.0007564846931082497
    - volume_fraction: 0.7059999999999998
      series: 4
      s_dev:
        peak: 0.1806541787369852
        peak_strain: 0.05573815979914565
        plateau: 0.14289041471669744
        plateau_standard_error: 0.0010057329856924537
      F_dev:
        peak: 0.13824015294419112
        peak_strain: 0.2805974085881288
        plateau: 0.10866644682356454
        plateau_standard_error: 0.0009769515488730557
    - volume_fraction: 0.7499999999999999
      series: 4
      s_dev:
        peak: 0.15233529541945906
        peak_strain: 0.28647855035843806
        plateau: 0.12258071737647441
        plateau_standard_error: 0.0010849078619764578
      F_dev:
        peak: 0.10625331700205373
        peak_strain: 0.28822842971321694
        plateau: 0.0802694248891542
        plateau_standard_error: 0.0007325423509029064
    - volume_fraction: 0.7809999999999998
      series: 4
      s_dev:
        peak: 0.1408223840072716
        peak_strain: 0.32462925537266774
        plateau: 0.11752189656439917
        plateau_standard_error: 0.0008417741473822942
      F_dev:
        peak: 0.08441642590897512
        peak_strain: 0.17238987682290036
        plateau: 0.06691049036193528
        plateau_standard_error: 0.00043887078782212297
    - volume_fraction: 0.8119999999999999
      series: 4
      s_dev:
        peak: 0.13093400165478325
        peak_strain: 0.29631827631756474
        plateau: 0.10840238646180501
        plateau_standard_error: 0.0007464124633863327
      F_dev:
        peak: 0.07190423066398319
        peak_strain: 0.29894309534973307
        plateau: 0.05563069478591971
        plateau_standard_error: 0.00040753000001226083
  ours:
    model:
      compression:
        nu_c: 0.6639369181199529
        C0: 5.889449540513172
        C1: 8.209337024156916
        alpha: 0.5579238451659622
        phi_c: 0.11803878031227413
        phi_v: 14.575112006812795
        g3: 1.2443951260614698
      bulk_modulus:
        p0: 0.04407897948514258
        gamma_p: 0.204184297369888
        nu_c: 0.6639369181199529
        g3: 1.2443951260614698
        pressure_exponent: 1
      a_I: 0.9299814258482507
      a_II: 1.060792280600812
      shear_modulus:
        ratio_max: 0.4817405115838309
        fabric_min: 4.291501950215699
        fabric_scale: 1.6436872109092648
        g_I: 153.1062508388351
      shear_evolution:
      - volume_fraction: 0.6910000000000001
        s_dev_max: 0.16504995719285098
        F_dev_max: 0.13900642807419308
        beta_F: 34.97050917628884
      - volume_fraction: 0.7059999999999998
        s_dev_max: 0.16442843273406887
        F_dev_max: 0.12836852222199985
        beta_F: 43.89495238235617
      - volume_fraction: 0.7499999999999999
        s_dev_max: 0.12032109255295254
        F_dev_max: 0.08404664424085666
        beta_F: 59.198220026143495
      - volume_fraction: 0.7809999999999998
        s_dev_max: 0.10761186921380297
        F_dev_max: 0.06848407977034167
        beta_F: 46.64011243492179
      - volume_fraction: 0.8119999999999999
        s_dev_max: 0.10800152498920482
        F_dev_max: 0.05646294504004905
        beta_F: 41.40816018070662
      s_dev_max_vs_nu:
        at_jamming: 0.18768211155338443
        decay: 2.867721978718983
        nu_c: 0.6639369181199529
      F_dev_max_vs_nu:
        at_jamming: 0.1740383726301162
        decay: 5.255450800424583
        nu_c: 0.6639369181199529
      beta_F_vs_nu:
        at_jamming: 41.837689942823985
        decay: -0.6084149471344927
        nu_c: 0.6639369181199529
    row_selections:
    - relation: compression branch
      source: results/n1000/mean/compress/w3/unloading.h5
      used: 171
      dropped:
        'not jammed: P* <= 0, C* = 0 or phi_r = 1': 27
        'not in equilibrium: E_kin/E_el > 0.01': 8
    shear_curves:
    - volume_fraction: 0.6910000000000001
      series: 4
      s_dev:
        peak: 0.18775075439047728
        peak_strain: 0.06733271448897608
        plateau: 0.14502941174361886
        plateau_standard_error: 0.0010608369439390384
      F_dev:
        peak: 0.1434191340359226
        peak_strain: 0.06645777481158663
        plateau: 0.1067431475072406
        plateau_standard_error: 0.0007564846931082497
    - volume_fraction: 0.7059999999999998
      series: 4
      s_dev:
        peak: 0.1806541787369852
        peak_strain: 0.05573815979914565
        plateau: 0.14289041471669744
        plateau_standard_error: 0.0010057329856924537
      F_dev:
        peak: 0.13824015294419112
        peak_strain: 0.2805974085881288
        plateau: 0.10866644682356454
        plateau_standard_error: 0.0009769515488730557
    - volume_fraction: 0.7499999999999999
      series: 4
      s_dev:
        peak: 0.15233529541945906
        peak_strain: 0.28647855035843806
        plateau: 0.12258071737647441
        plateau_standard_error: 0.0010849078619764578
      F_dev:
        peak: 0.10625331700205373
        peak_strain: 0.28822842971321694
        plateau: 0.0802694248891542
        plateau_standard_error: 0.0007325423509029064
    - volume_fraction: 0.7809999999999998
      series: 4
      s_dev:
        peak: 0.1408223840072716
        peak_strain: 0.32462925537266774
        plateau: 0.11752189656439917
        plateau_standard_error: 0.0008417741473822942
      F_dev:
        peak: 0.08441642590897512
        peak_strain: 0.17238987682290036
        plateau: 0.06691049036193528
        plateau_standard_error: 0.00043887078782212297
    - volume_fraction: 0.8119999999999999
      series: 4
      s_dev:
        peak: 0.13093400165478325
        peak_strain: 0.29631827631756474
        plateau: 0.10840238646180501
        plateau_standard_error: 0.0007464124633863327
      F_dev:
        peak: 0.07190423066398319
        peak_strain: 0.29894309534973307
        plateau: 0.05563069478591971
        plateau_standard_error: 0.00040753000001226083
  free:
    model:
      compression:
        nu_c: 0.6639369181199529
        C0: 5.889449540513172
        C1: 8.209337024156916
        alpha: 0.5579238451659622
        phi_c: 0.11803878031227413
        phi_v: 14.575112006812795
        g3: 1.2443951260614698
      bulk_modulus:
        p0: 0.0440536165857478
        gamma_p: 0.2032893675384818
        nu_c: 0.6638558469858159
        g3: 1.2443951260614698
        pressure_exponent: 1
      a_I: 0.7480248972725145
      a_II: 0.8584400731432836
      shear_modulus:
        ratio_max: 0.4753418548960344
        fabric_min: 4.887202043939329
        fabric_scale: 1.1046734835893146
        g_I: 142.8278333912426
      shear_evolution:
      - volume_fraction: 0.6910000000000001
        s_dev_max: 0.14689321752025053
        F_dev_max: 0.11020361720775407
        beta_F: 144.75149060539056
      - volume_fraction: 0.7059999999999998
        s_dev_max: 0.15056350399312265
        F_dev_max: 0.11852124995552316
        beta_F: 64.48286939850479
      - volume_fraction: 0.7499999999999999
        s_dev_max: 0.11767101417846558
        F_dev_max: 0.07271472930888209
        beta_F: 204.46596673059818
      - volume_fraction: 0.7809999999999998
        s_dev_max: 0.11905418848450784
        F_dev_max: 0.0677809611589262
        beta_F: 109.13548128591631
      - volume_fraction: 0.8119999999999999
        s_dev_max: 0.10637930833005842
        F_dev_max: 0.053689943247826596
        beta_F: 51.29274629923363
      - volume_fraction: 0.6910000000000003
        s_dev_max: 0.15155962879775617
        F_dev_max: 0.1249241782035575
        beta_F: 44.71269568083534
      - volume_fraction: 0.7059999999999996
        s_dev_max: 0.14765092189182955
        F_dev_max: 0.1166732569138851
        beta_F: 62.081111849480905
      - volume_fraction: 0.75
        s_dev_max: 0.12249619210719098
        F_dev_max: 0.08383219400724705
        beta_F: 53.636197447476526
      - volume_fraction: 0.781
        s_dev_max: 0.12493713584543864
        F_dev_max: 0.07462755579198527
        beta_F: 20.99396640515188
      - volume_fraction: 0.812
        s_dev_max: 0.11567262747738917
        F_dev_max: 0.05689227909259045
        beta_F: 19.634777874352704
      - volume_fraction: 0.6910000000000002
        s_dev_max: 0.15229748047869657
        F_dev_max: 0.11278529602623996
        beta_F: 84.85308569498737
      - volume_fraction: 0.706
        s_dev_max: 0.15258269374927302
        F_dev_max: 0.11383035405222837
        beta_F: 61.149205476054824
      - volume_fraction: 0.7499999999999998
        s_dev_max: 0.13788590117047514
        F_dev_max: 22.717101171774118
        beta_F: 0.00486244795496036
      - volume_fraction: 0.7809999999999998
        s_dev_max: 0.1164773126408668
        F_dev_max: 0.06785995697074584
        beta_F: 27.930930986421764
      - volume_fraction: 0.8119999999999995
        s_dev_max: 0.10750626020949268
        F_dev_max: 54.260532742448184
        beta_F: 0.0006841137625470274
      - volume_fraction: 0.6909999999999998
        s_dev_max: 0.15262870232355594
        F_dev_max: 0.11152339642606121
        beta_F: 94.68920952631474
      - volume_fraction: 0.7059999999999997
        s_dev_max: 0.14269045497080987
        F_dev_max: 0.10329298812541261
        beta_F: 72.92829961601068
      - volume_fraction: 0.7500000000000002
        s_dev_max: 0.12305200186011601
        F_dev_max: 0.07861615512825446
        beta_F: 93.854307250057
      - volume_fraction: 0.7810000000000001
        s_dev_max: 0.11267496872493919
        F_dev_max: 0.06792710330177344
        beta_F: 66.57818102704715
      - volume_fraction: 0.8120000000000002
        s_dev_max: 0.09415601707591317
        F_dev_max: 0.055359224025421
        beta_F: 60.003566308471754
      s_dev_max_vs_nu:
        at_jamming: 0.16514308686129503
        decay: 1.9742571695795665
        nu_c: 0.6638558469858159
      F_dev_max_vs_nu:
        at_jamming: 1.0313677420797218e-06
        decay: -73.46725365136327
        nu_c: 0.6638558469858159
      beta_F_vs_nu:
        at_jamming: 101.79431908297688
        decay: 3.519710662664916
        nu_c: 0.6638558469858159
    row_selections:
    - relation: compression branch
      source: results/n1000/mean/compress/w3/unloading.h5
      used: 171
      dropped:
        'not jammed: P* <= 0, C* = 0 or phi_r = 1': 27
        'not in equilibrium: E_kin/E_el > 0.01': 8
fits:
- calibration: paper
  name: compression_branch
  equation: P* = p0 F_v/(g3 nu_c) x (1 - gamma_p x) (integral of Eq. (B)); C* = C0
    + C1 (nu/nu_c - 1)^alpha; phi_r = phi_c exp(-phi_v (nu/nu_c - 1))
  data: 'results/n1000/mean/compress/w3/unloading.h5 (branch: unloading), 171 rows
    used, 27 left out (not jammed: P* <= 0, C* = 0 or phi_r = 1), 8 left out (not
    in equilibrium: E_kin/E_el > 0.01)'
  condition_number: 1004.3753271265974
  iterations: 6
  parameters:
    p0:
      value: 0.04095986077363791
      standard_error: 2.947113567903079e-05
      n_points: 513
      dof: 505
      r_squared: 0.9999856418852747
      reduced_chi2: 3.310125186387242
      flag: ok
    gamma_p:
      value: 0.0183124857841734
      standard_error: 0.004551020093384539
      n_points: 513
      dof: 505
      r_squared: 0.9999856418852747
      reduced_chi2: 3.310125186387242
      flag: ok
    nu_c:
      value: 0.6639369181189618
      standard_error: 9.321961485460044e-06
      n_points: 513
      dof: 505
      r_squared: 0.9999856418852747
      reduced_chi2: 3.310125186387242
      flag: ok
    C0:
      value: 5.889449540413183
      standard_error: 0.020215541048422783
      n_points: 513
      dof: 505
      r_squared: 0.9999856418852747
      reduced_chi2: 3.310125186387242
      flag: ok
    C1:
      value: 8.20933702414137
      standard_error: 0.039316402451259246
      n_points: 513
      dof: 505
      r_squared: 0.9999856418852747
      reduced_chi2: 3.310125186387242
      flag: ok
    alpha:
      value: 0.5579238451495565
      standard_error: 0.00592376544306214
      n_points: 513
      dof: 505
      r_squared: 0.9999856418852747
      reduced_chi2: 3.310125186387242
      flag: ok
    phi_c:
      value: 0.11803877752606282
      standard_error: 0.003254165318850187
      n_points: 513
      dof: 505
      r_squared: 0.9999856418852747
      reduced_chi2: 3.310125186387242
      flag: ok
    phi_v:
      value: 14.575111805812439
      standard_error: 0.2058170750187539
      n_points: 513
      dof: 505
      r_squared: 0.9999856418852747
      reduced_chi2: 3.310125186387242
      flag: ok
- calibration: paper
  name: bulk_modulus
  equation: Eq. (B), nu_c = 0.658 (the paper's) and g3 = 1.22 held
  data: results/n1000/r1/path/w3/nu0.691.h5, results/n1000/r1/path/w3/nu0.706.h5,
    results/n1000/r1/path/w3/nu0.75.h5, results/n1000/r1/path/w3/nu0.781.h5, results/n1000/r1/path/w3/nu0.812.h5,
    results/n1000/r2/path/w3/nu0.691.h5, results/n1000/r2/path/w3/nu0.706.h5, results/n1000/r2/path/w3/nu0.75.h5,
    results/n1000/r2/path/w3/nu0.781.h5, results/n1000/r2/path/w3/nu0.812.h5, results/n1000/r3/path/w3/nu0.691.h5,
    results/n1000/r3/path/w3/nu0.706.h5, results/n1000/r3/path/w3/nu0.75.h5, results/n1000/r3/path/w3/nu0.781.h5,
    results/n1000/r3/path/w3/nu0.812.h5, results/n1000/r4/path/w3/nu0.691.h5, results/n1000/r4/path/w3/nu0.706.h5,
    results/n1000/r4/path/w3/nu0.75.h5, results/n1000/r4/path/w3/nu0.781.h5, results/n1000/r4/path/w3/nu0.812.h5
    (160 rows)
  condition_number: 31.96680454404826
  iterations: 1
  parameters:
    p0:
      value: 0.041399543108862694
      standard_error: 0.00021566911034574674
      n_points: 160
      dof: 158
      r_squared: 0.9885842807765447
      reduced_chi2: 0.00014675263644450665
      flag: ok
    gamma_p:
      value: 0.13855459304179235
      standard_error: 0.01821835763465685
      n_points: 160
      dof: 158
      r_squared: 0.9885842807765447
      reduced_chi2: 0.00014675263644450665
      flag: ok
- calibration: paper
  name: first_anisotropy_modulus
  equation: Eq. (A_1) with F_dev along the path, dev(F):H0/|H0|
  data: results/n1000/r1/path/w3/nu0.691.h5, results/n1000/r1/path/w3/nu0.706.h5,
    results/n1000/r1/path/w3/nu0.75.h5, results/n1000/r1/path/w3/nu0.781.h5, results/n1000/r1/path/w3/nu0.812.h5,
    results/n1000/r2/path/w3/nu0.691.h5, results/n1000/r2/path/w3/nu0.706.h5, results/n1000/r2/path/w3/nu0.75.h5,
    results/n1000/r2/path/w3/nu0.781.h5, results/n1000/r2/path/w3/nu0.812.h5, results/n1000/r3/path/w3/nu0.691.h5,
    results/n1000/r3/path/w3/nu0.706.h5, results/n1000/r3/path/w3/nu0.75.h5, results/n1000/r3/path/w3/nu0.781.h5,
    results/n1000/r3/path/w3/nu0.812.h5, results/n1000/r4/path/w3/nu0.691.h5, results/n1000/r4/path/w3/nu0.706.h5,
    results/n1000/r4/path/w3/nu0.75.h5, results/n1000/r4/path/w3/nu0.781.h5, results/n1000/r4/path/w3/nu0.812.h5
    (160 rows)
  condition_number: 1
  iterations: 0
  parameters:
    a_I:
      value: 0.9299814258482507
      standard_error: 0.028838764118850464
      n_points: 160
      dof: 159
      r_squared: 0.6049704146029224
      reduced_chi2: 0.00012740902063069554
      flag: ok
- calibration: paper
  name: second_anisotropy_modulus
  equation: Eq. (A_2) with F_dev along the path, dev(F):H0/|H0|
  data: results/n1000/r1/path/w3/nu0.691.h5, results/n1000/r1/path/w3/nu0.706.h5,
    results/n1000/r1/path/w3/nu0.75.h5, results/n1000/r1/path/w3/nu0.781.h5, results/n1000/r1/path/w3/nu0.812.h5,
    results/n1000/r2/path/w3/nu0.691.h5, results/n1000/r2/path/w3/nu0.706.h5, results/n1000/r2/path/w3/nu0.75.h5,
    results/n1000/r2/path/w3/nu0.781.h5, results/n1000/r2/path/w3/nu0.812.h5, results/n1000/r3/path/w3/nu0.691.h5,
    results/n1000/r3/path/w3/nu0.706.h5, results/n1000/r3/path/w3/nu0.75.h5, results/n1000/r3/path/w3/nu0.781.h5,
    results/n1000/r3/path/w3/nu0.812.h5, results/n1000/r4/path/w3/nu0.691.h5, results/n1000/r4/path/w3/nu0.706.h5,
    results/n1000/r4/path/w3/nu0.75.h5, results/n1000/r4/path/w3/nu0.781.h5, results/n1000/r4/path/w3/nu0.812.h5
    (160 rows)
  condition_number: 1
  iterations: 0
  parameters:
    a_II:
      value: 1.060792280600812
      standard_error: 0.029296502569117127
      n_points: 160
      dof: 159
      r_squared: 0.6259627200097517
      reduced_chi2: 0.00013148567555841187
      flag: ok
- calibration: paper
  name: first_anisotropy_modulus_magnitude
  equation: Eq. (A_1) with F_dev = Fsgn sqrt(2 J2)
  data: results/n1000/r1/path/w3/nu0.691.h5, results/n1000/r1/path/w3/nu0.706.h5,
    results/n1000/r1/path/w3/nu0.75.h5, results/n1000/r1/path/w3/nu0.781.h5, results/n1000/r1/path/w3/nu0.812.h5,
    results/n1000/r2/path/w3/nu0.691.h5, results/n1000/r2/path/w3/nu0.706.h5, results/n1000/r2/path/w3/nu0.75.h5,
    results/n1000/r2/path/w3/nu0.781.h5, results/n1000/r2/path/w3/nu0.812.h5, results/n1000/r3/path/w3/nu0.691.h5,
    results/n1000/r3/path/w3/nu0.706.h5, results/n1000/r3/path/w3/nu0.75.h5, results/n1000/r3/path/w3/nu0.781.h5,
    results/n1000/r3/path/w3/nu0.812.h5, results/n1000/r4/path/w3/nu0.691.h5, results/n1000/r4/path/w3/nu0.706.h5,
    results/n1000/r4/path/w3/nu0.75.h5, results/n1000/r4/path/w3/nu0.781.h5, results/n1000/r4/path/w3/nu0.812.h5
    (160 rows)
  condition_number: 1
  iterations: 0
  parameters:
    a_I:
      value: 0.7480248972725145
      standard_error: 0.028347652013660903
      n_points: 160
      dof: 159
      r_squared: 0.4462725383917996
      reduced_chi2: 0.00017859389824918115
      flag: ok
- calibration: paper
  name: second_anisotropy_modulus_magnitude
  equation: Eq. (A_2) with F_dev = Fsgn sqrt(2 J2)
  data: results/n1000/r1/path/w3/nu0.691.h5, results/n1000/r1/path/w3/nu0.706.h5,
    results/n1000/r1/path/w3/nu0.75.h5, results/n1000/r1/path/w3/nu0.781.h5, results/n1000/r1/path/w3/nu0.812.h5,
    results/n1000/r2/path/w3/nu0.691.h5, results/n1000/r2/path/w3/nu0.706.h5, results/n1000/r2/path/w3/nu0.75.h5,
    results/n1000/r2/path/w3/nu0.781.h5, results/n1000/r2/path/w3/nu0.812.h5, results/n1000/r3/path/w3/nu0.691.h5,
    results/n1000/r3/path/w3/nu0.706.h5, results/n1000/r3/path/w3/nu0.75.h5, results/n1000/r3/path/w3/nu0.781.h5,
    results/n1000/r3/path/w3/nu0.812.h5, results/n1000/r4/path/w3/nu0.691.h5, results/n1000/r4/path/w3/nu0.706.h5,
    results/n1000/r4/path/w3/nu0.75.h5, results/n1000/r4/path/w3/nu0.781.h5, results/n1000/r4/path/w3/nu0.812.h5
    (160 rows)
  condition_number: 1
  iterations: 0
  parameters:
    a_II:
      value: 0.8584400731432836
      standard_error: 0.02890187533806523
      n_points: 160
      dof: 159
      r_squared: 0.47189421341933235
      reduced_chi2: 0.0001856455220631375
      flag: ok
- calibration: paper
  name: octahedral_shear_modulus
  equation: Eq. (G) with (G/B)_ini from Eq. (iso_GB); F_v^min = 4.16975 held (the
    jamming fabric)
  data: results/n1000/r1/path/w3/nu0.691.h5, results/n1000/r1/path/w3/nu0.706.h5,
    results/n1000/r1/path/w3/nu0.75.h5, results/n1000/r1/path/w3/nu0.781.h5, results/n1000/r1/path/w3/nu0.812.h5,
    results/n1000/r2/path/w3/nu0.691.h5, results/n1000/r2/path/w3/nu0.706.h5, results/n1000/r2/path/w3/nu0.75.h5,
    results/n1000/r2/path/w3/nu0.781.h5, results/n1000/r2/path/w3/nu0.812.h5, results/n1000/r3/path/w3/nu0.691.h5,
    results/n1000/r3/path/w3/nu0.706.h5, results/n1000/r3/path/w3/nu0.75.h5, results/n1000/r3/path/w3/nu0.781.h5,
    results/n1000/r3/path/w3/nu0.812.h5, results/n1000/r4/path/w3/nu0.691.h5, results/n1000/r4/path/w3/nu0.706.h5,
    results/n1000/r4/path/w3/nu0.75.h5, results/n1000/r4/path/w3/nu0.781.h5, results/n1000/r4/path/w3/nu0.812.h5
    (160 rows)
  condition_number: 32.33113262022198
  iterations: 6
  parameters:
    ratio_max:
      value: 0.4862570726436226
      standard_error: 0.019732733974085117
      n_points: 160
      dof: 157
      r_squared: 0.37362281919508034
      reduced_chi2: 0.00566175490278984
      flag: ok
    fabric_scale:
      value: 1.7764498372603146
      standard_error: 0.18513123938435933
      n_points: 160
      dof: 157
      r_squared: 0.37362281919508034
      reduced_chi2: 0.00566175490278984
      flag: ok
    g_I:
      value: 151.96358166193414
      standard_error: 31.90389046266854
      n_points: 160
      dof: 157
      r_squared: 0.37362281919508034
      reduced_chi2: 0.00566175490278984
      flag: ok
- calibration: paper
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n1000/r1/shear/w3/nu0.691/series.h5, results/n1000/r2/shear/w3/nu0.691/series.h5,
    results/n1000/r3/shear/w3/nu0.691/series.h5, results/n1000/r4/shear/w3/nu0.691/series.h5
    (mean of 4 series), 115 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.6910000000000001
  condition_number: 10.687647386123178
  iterations: 9
  parameters:
    s_dev_max:
      value: 0.16504995719285098
      standard_error: 0.001986259053301943
      n_points: 115
      dof: 112
      r_squared: 0.8799010416597842
      reduced_chi2: 0.0001923589500785177
      flag: ok
    s_dev_initial:
      value: 0.007336037830286225
      standard_error: 0.006576435264600893
      n_points: 115
      dof: 112
      r_squared: 0.8799010416597842
      reduced_chi2: 0.0001923589500785177
      flag: ok
    beta_s:
      value: 67.90242316984988
      standard_error: 5.159155136961027
      n_points: 115
      dof: 112
      r_squared: 0.8799010416597842
      reduced_chi2: 0.0001923589500785177
      flag: ok
- calibration: paper
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n1000/r1/shear/w3/nu0.691/series.h5, results/n1000/r2/shear/w3/nu0.691/series.h5,
    results/n1000/r3/shear/w3/nu0.691/series.h5, results/n1000/r4/shear/w3/nu0.691/series.h5
    (mean of 4 series), 115 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.6910000000000001
  condition_number: 31.778476534261223
  iterations: 6
  parameters:
    F_dev_max:
      value: 0.13900642807419308
      standard_error: 0.0031221553384634714
      n_points: 115
      dof: 112
      r_squared: 0.8814693477447103
      reduced_chi2: 0.00012734330204972592
      flag: ok
    F_dev_initial:
      value: 0.022644217176617836
      standard_error: 0.004296275844094594
      n_points: 115
      dof: 112
      r_squared: 0.8814693477447103
      reduced_chi2: 0.00012734330204972592
      flag: ok
    beta_F:
      value: 34.97050917628884
      standard_error: 3.4143712370166157
      n_points: 115
      dof: 112
      r_squared: 0.8814693477447103
      reduced_chi2: 0.00012734330204972592
      flag: ok
- calibration: paper
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n1000/r1/shear/w3/nu0.706/series.h5, results/n1000/r2/shear/w3/nu0.706/series.h5,
    results/n1000/r3/shear/w3/nu0.706/series.h5, results/n1000/r4/shear/w3/nu0.706/series.h5
    (mean of 4 series), 115 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.7059999999999998
  condition_number: 18.18579907002075
  iterations: 11
  parameters:
    s_dev_max:
      value: 0.16442843273406887
      standard_error: 0.002566499176936051
      n_points: 115
      dof: 112
      r_squared: 0.8878701492746243
      reduced_chi2: 0.00016798028028086436
      flag: ok
    s_dev_initial:
      value: 0.024527809397804735
      standard_error: 0.005254432301610931
      n_points: 115
      dof: 112
      r_squared: 0.8878701492746243
      reduced_chi2: 0.00016798028028086436
      flag: ok
    beta_s:
      value: 45.95714536768352
      standard_error: 3.794650860865197
      n_points: 115
      dof: 112
      r_squared: 0.8878701492746243
      reduced_chi2: 0.00016798028028086436
      flag: ok
- calibration: paper
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n1000/r1/shear/w3/nu0.706/series.h5, results/n1000/r2/shear/w3/nu0.706/series.h5,
    results/n1000/r3/shear/w3/nu0.706/series.h5, results/n1000/r4/shear/w3/nu0.706/series.h5
    (mean of 4 series), 115 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.7059999999999998
  condition_number: 19.76353291297876
  iterations: 14
  parameters:
    F_dev_max:
      value: 0.12836852222199985
      standard_error: 0.001996504416907707
      n_points: 115
      dof: 112
      r_squared: 0.8890389809362469
      reduced_chi2: 9.196103526265416e-05
      flag: ok
    F_dev_initial:
      value: 0.024844717444346506
      standard_error: 0.0038329922040016545
      n_points: 115
      dof: 112
      r_squared: 0.8890389809362469
      reduced_chi2: 9.196103526265416e-05
      flag: ok
    beta_F:
      value: 43.89495238235617
      standard_error: 3.675607677195401
      n_points: 115
      dof: 112
      r_squared: 0.8890389809362469
      reduced_chi2: 9.196103526265416e-05
      flag: ok
- calibration: paper
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n1000/r1/shear/w3/nu0.75/series.h5, results/n1000/r2/shear/w3/nu0.75/series.h5,
    results/n1000/r3/shear/w3/nu0.75/series.h5, results/n1000/r4/shear/w3/nu0.75/series.h5
    (mean of 4 series), 115 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.7499999999999999
  condition_number: 10.8566743868834
  iterations: 10
  parameters:
    s_dev_max:
      value: 0.12032109255295254
      standard_error: 0.0016393913506750116
      n_points: 115
      dof: 112
      r_squared: 0.8498396443151646
      reduced_chi2: 0.00012115273819924737
      flag: ok
    s_dev_initial:
      value: 0.014739875904041608
      standard_error: 0.004852212522449576
      n_points: 115
      dof: 112
      r_squared: 0.8498396443151646
      reduced_chi2: 0.00012115273819924737
      flag: ok
    beta_s:
      value: 64.05737750809988
      standard_error: 5.64081014885125
      n_points: 115
      dof: 112
      r_squared: 0.8498396443151646
      reduced_chi2: 0.00012115273819924737
      flag: ok
- calibration: paper
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n1000/r1/shear/w3/nu0.75/series.h5, results/n1000/r2/shear/w3/nu0.75/series.h5,
    results/n1000/r3/shear/w3/nu0.75/series.h5, results/n1000/r4/shear/w3/nu0.75/series.h5
    (mean of 4 series), 115 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.7499999999999999
  condition_number: 12.00873866538855
  iterations: 9
  parameters:
    F_dev_max:
      value: 0.08404664424085666
      standard_error: 0.0008704289350655116
      n_points: 115
      dof: 112
      r_squared: 0.8695383123094567
      reduced_chi2: 3.0521273689794706e-05
      flag: ok
    F_dev_initial:
      value: 0.02751802653107597
      standard_error: 0.0023727921055559467
      n_points: 115
      dof: 112
      r_squared: 0.8695383123094567
      reduced_chi2: 3.0521273689794706e-05
      flag: ok
    beta_F:
      value: 59.198220026143495
      standard_error: 4.897155251548177
      n_points: 115
      dof: 112
      r_squared: 0.8695383123094567
      reduced_chi2: 3.0521273689794706e-05
      flag: ok
- calibration: paper
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n1000/r1/shear/w3/nu0.781/series.h5, results/n1000/r2/shear/w3/nu0.781/series.h5,
    results/n1000/r3/shear/w3/nu0.781/series.h5, results/n1000/r4/shear/w3/nu0.781/series.h5
    (mean of 4 series), 116 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.7809999999999998
  condition_number: 18.856217681254336
  iterations: 9
  parameters:
    s_dev_max:
      value: 0.10761186921380297
      standard_error: 0.0011322648989864931
      n_points: 116
      dof: 113
      r_squared: 0.9331141020531307
      reduced_chi2: 2.988356457979402e-05
      flag: ok
    s_dev_initial:
      value: 0.031478259526202305
      standard_error: 0.0020696582827842403
      n_points: 116
      dof: 113
      r_squared: 0.9331141020531307
      reduced_chi2: 2.988356457979402e-05
      flag: ok
    beta_s:
      value: 43.63978389425379
      standard_error: 2.764880486239843
      n_points: 116
      dof: 113
      r_squared: 0.9331141020531307
      reduced_chi2: 2.988356457979402e-05
      flag: ok
- calibration: paper
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n1000/r1/shear/w3/nu0.781/series.h5, results/n1000/r2/shear/w3/nu0.781/series.h5,
    results/n1000/r3/shear/w3/nu0.781/series.h5, results/n1000/r4/shear/w3/nu0.781/series.h5
    (mean of 4 series), 116 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.7809999999999998
  condition_number: 16.68580868394158
  iterations: 8
  parameters:
    F_dev_max:
      value: 0.06848407977034167
      standard_error: 0.0010851092658635015
      n_points: 116
      dof: 113
      r_squared: 0.839478029769832
      reduced_chi2: 3.1664820176430915e-05
      flag: ok
    F_dev_initial:
      value: 0.020153240801780655
      standard_error: 0.002170202915338695
      n_points: 116
      dof: 113
      r_squared: 0.839478029769832
      reduced_chi2: 3.1664820176430915e-05
      flag: ok
    beta_F:
      value: 46.64011243492179
      standard_error: 4.693005580150492
      n_points: 116
      dof: 113
      r_squared: 0.839478029769832
      reduced_chi2: 3.1664820176430915e-05
      flag: ok
- calibration: paper
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n1000/r1/shear/w3/nu0.812/series.h5, results/n1000/r2/shear/w3/nu0.812/series.h5,
    results/n1000/r3/shear/w3/nu0.812/series.h5, results/n1000/r4/shear/w3/nu0.812/series.h5
    (mean of 4 series), 115 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.8119999999999999
  condition_number: 19.687309290197287
  iterations: 8
  parameters:
    s_dev_max:
      value: 0.10800152498920482
      standard_error: 0.0011465307585133582
      n_points: 115
      dof: 112
      r_squared: 0.946089727954149
      reduced_chi2: 3.038934760155065e-05
      flag: ok
    s_dev_initial:
      value: 0.020013331991593074
      standard_error: 0.0021987543581553914
      n_points: 115
      dof: 112
      r_squared: 0.946089727954149
      reduced_chi2: 3.038934760155065e-05
      flag: ok
    beta_s:
      value: 43.939781410193994
      standard_error: 2.4854896363973564
      n_points: 115
      dof: 112
      r_squared: 0.946089727954149
      reduced_chi2: 3.038934760155065e-05
      flag: ok
- calibration: paper
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n1000/r1/shear/w3/nu0.812/series.h5, results/n1000/r2/shear/w3/nu0.812/series.h5,
    results/n1000/r3/shear/w3/nu0.812/series.h5, results/n1000/r4/shear/w3/nu0.812/series.h5
    (mean of 4 series), 115 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.8119999999999999
  condition_number: 22.041620928392412
  iterations: 6
  parameters:
    F_dev_max:
      value: 0.05646294504004905
      standard_error: 0.0012950551773549931
      n_points: 115
      dof: 112
      r_squared: 0.7970388486233881
      reduced_chi2: 3.3806448885107756e-05
      flag: ok
    F_dev_initial:
      value: 0.01283362994918456
      standard_error: 0.0022782141642520948
      n_points: 115
      dof: 112
      r_squared: 0.7970388486233881
      reduced_chi2: 3.3806448885107756e-05
      flag: ok
    beta_F:
      value: 41.40816018070662
      standard_error: 5.090311283593755
      n_points: 115
      dof: 112
      r_squared: 0.7970388486233881
      reduced_chi2: 3.3806448885107756e-05
      flag: ok
- calibration: paper
  name: s_dev_max_vs_volume_fraction
  equation: q = q_c exp(-b (nu/nu_c - 1))
  data: per-series fits above, nu_c = 0.658
  condition_number: 14.068377720063282
  iterations: 5
  parameters:
    s_dev_max_at_jamming:
      value: 0.1925571091283732
      standard_error: 0.011917137201433668
      n_points: 5
      dof: 3
      r_squared: 0.9241663423069151
      reduced_chi2: 8.708604991746799e-05
      flag: ok
    s_dev_max_decay:
      value: 2.8420788337920726
      standard_error: 0.4819803721020726
      n_points: 5
      dof: 3
      r_squared: 0.9241663423069151
      reduced_chi2: 8.708604991746799e-05
      flag: ok
- calibration: paper
  name: F_dev_max_vs_volume_fraction
  equation: q = q_c exp(-b (nu/nu_c - 1))
  data: per-series fits above, nu_c = 0.658
  condition_number: 13.23786920237915
  iterations: 4
  parameters:
    F_dev_max_at_jamming:
      value: 0.18241238989178757
      standard_error: 0.0056466580785596915
      n_points: 5
      dof: 3
      r_squared: 0.9928936371729963
      reduced_chi2: 1.2691547093748772e-05
      flag: ok
    F_dev_max_decay:
      value: 5.208456605105847
      standard_error: 0.2824324970698442
      n_points: 5
      dof: 3
      r_squared: 0.9928936371729963
      reduced_chi2: 1.2691547093748772e-05
      flag: ok
- calibration: paper
  name: beta_F_vs_volume_fraction
  equation: q = q_c exp(-b (nu/nu_c - 1))
  data: per-series fits above, nu_c = 0.658
  condition_number: 19.144192239582555
  iterations: 7
  parameters:
    beta_F_at_jamming:
      value: 41.610692476832526
      standard_error: 9.451012547917268
      n_points: 5
      dof: 3
      r_squared: 0.061298028691441964
      reduced_chi2: 99.73560192472594
      flag: ok
    beta_F_decay:
      value: -0.602974509263403
      standard_error: 1.4359299880497667
      n_points: 5
      dof: 3
      r_squared: 0.061298028691441964
      reduced_chi2: 99.73560192472594
      flag: ok
- calibration: ours
  name: isotropic_fabric_scale
  equation: Eq. (Fveqn)
  data: 'results/n1000/mean/compress/w3/unloading.h5 (branch: unloading), 171 rows
    used, 27 left out (not jammed: P* <= 0, C* = 0 or phi_r = 1), 8 left out (not
    in equilibrium: E_kin/E_el > 0.01)'
  condition_number: 1
  iterations: 0
  parameters:
    g3:
      value: 1.2443951260614698
      standard_error: 0.0007727849791930174
      n_points: 171
      dof: 170
      r_squared: 0.9978815610580171
      reduced_chi2: 0.0037831808804729486
      flag: ok
- calibration: ours
  name: compression_branch
  equation: P* = p0 F_v/(g3 nu_c) x (1 - gamma_p x) (integral of Eq. (B)); C* = C0
    + C1 (nu/nu_c - 1)^alpha; phi_r = phi_c exp(-phi_v (nu/nu_c - 1))
  data: 'results/n1000/mean/compress/w3/unloading.h5 (branch: unloading), 171 rows
    used, 27 left out (not jammed: P* <= 0, C* = 0 or phi_r = 1), 8 left out (not
    in equilibrium: E_kin/E_el > 0.01)'
  condition_number: 1004.3753269237538
  iterations: 6
  parameters:
    p0:
      value: 0.04177889435743167
      standard_error: 3.0060440827663307e-05
      n_points: 513
      dof: 505
      r_squared: 0.9999856418852745
      reduced_chi2: 3.3101251863654153
      flag: ok
    gamma_p:
      value: 0.018312486475823633
      standard_error: 0.004551020116449011
      n_points: 513
      dof: 505
      r_squared: 0.9999856418852745
      reduced_chi2: 3.3101251863654153
      flag: ok
    nu_c:
      value: 0.6639369181199529
      standard_error: 9.321961523453705e-06
      n_points: 513
      dof: 505
      r_squared: 0.9999856418852745
      reduced_chi2: 3.3101251863654153
      flag: ok
    C0:
      value: 5.889449540513172
      standard_error: 0.020215541046317204
      n_points: 513
      dof: 505
      r_squared: 0.9999856418852745
      reduced_chi2: 3.3101251863654153
      flag: ok
    C1:
      value: 8.209337024156916
      standard_error: 0.039316402455471695
      n_points: 513
      dof: 505
      r_squared: 0.9999856418852745
      reduced_chi2: 3.3101251863654153
      flag: ok
    alpha:
      value: 0.5579238451659622
      standard_error: 0.005923765443083344
      n_points: 513
      dof: 505
      r_squared: 0.9999856418852745
      reduced_chi2: 3.3101251863654153
      flag: ok
    phi_c:
      value: 0.11803878031227413
      standard_error: 0.0032541653647999323
      n_points: 513
      dof: 505
      r_squared: 0.9999856418852745
      reduced_chi2: 3.3101251863654153
      flag: ok
    phi_v:
      value: 14.575112006812795
      standard_error: 0.20581707536820595
      n_points: 513
      dof: 505
      r_squared: 0.9999856418852745
      reduced_chi2: 3.3101251863654153
      flag: ok
- calibration: ours
  name: bulk_modulus
  equation: Eq. (B), nu_c = 0.663937 (the compression branch's) and g3 = 1.2444 held
  data: results/n1000/r1/path/w3/nu0.691.h5, results/n1000/r1/path/w3/nu0.706.h5,
    results/n1000/r1/path/w3/nu0.75.h5, results/n1000/r1/path/w3/nu0.781.h5, results/n1000/r1/path/w3/nu0.812.h5,
    results/n1000/r2/path/w3/nu0.691.h5, results/n1000/r2/path/w3/nu0.706.h5, results/n1000/r2/path/w3/nu0.75.h5,
    results/n1000/r2/path/w3/nu0.781.h5, results/n1000/r2/path/w3/nu0.812.h5, results/n1000/r3/path/w3/nu0.691.h5,
    results/n1000/r3/path/w3/nu0.706.h5, results/n1000/r3/path/w3/nu0.75.h5, results/n1000/r3/path/w3/nu0.781.h5,
    results/n1000/r3/path/w3/nu0.812.h5, results/n1000/r4/path/w3/nu0.691.h5, results/n1000/r4/path/w3/nu0.706.h5,
    results/n1000/r4/path/w3/nu0.75.h5, results/n1000/r4/path/w3/nu0.781.h5, results/n1000/r4/path/w3/nu0.812.h5
    (160 rows)
  condition_number: 28.141051263874807
  iterations: 1
  parameters:
    p0:
      value: 0.04407897948514258
      standard_error: 0.0002154041504222022
      n_points: 160
      dof: 158
      r_squared: 0.9886825181454076
      reduced_chi2: 0.00014548976438223898
      flag: ok
    gamma_p:
      value: 0.204184297369888
      standard_error: 0.017588382491917697
      n_points: 160
      dof: 158
      r_squared: 0.9886825181454076
      reduced_chi2: 0.00014548976438223898
      flag: ok
- calibration: ours
  name: first_anisotropy_modulus
  equation: Eq. (A_1) with F_dev along the path, dev(F):H0/|H0|
  data: results/n1000/r1/path/w3/nu0.691.h5, results/n1000/r1/path/w3/nu0.706.h5,
    results/n1000/r1/path/w3/nu0.75.h5, results/n1000/r1/path/w3/nu0.781.h5, results/n1000/r1/path/w3/nu0.812.h5,
    results/n1000/r2/path/w3/nu0.691.h5, results/n1000/r2/path/w3/nu0.706.h5, results/n1000/r2/path/w3/nu0.75.h5,
    results/n1000/r2/path/w3/nu0.781.h5, results/n1000/r2/path/w3/nu0.812.h5, results/n1000/r3/path/w3/nu0.691.h5,
    results/n1000/r3/path/w3/nu0.706.h5, results/n1000/r3/path/w3/nu0.75.h5, results/n1000/r3/path/w3/nu0.781.h5,
    results/n1000/r3/path/w3/nu0.812.h5, results/n1000/r4/path/w3/nu0.691.h5, results/n1000/r4/path/w3/nu0.706.h5,
    results/n1000/r4/path/w3/nu0.75.h5, results/n1000/r4/path/w3/nu0.781.h5, results/n1000/r4/path/w3/nu0.812.h5
    (160 rows)
  condition_number: 1
  iterations: 0
  parameters:
    a_I:
      value: 0.9299814258482507
      standard_error: 0.028838764118850464
      n_points: 160
      dof: 159
      r_squared: 0.6049704146029224
      reduced_chi2: 0.00012740902063069554
      flag: ok
- calibration: ours
  name: second_anisotropy_modulus
  equation: Eq. (A_2) with F_dev along the path, dev(F):H0/|H0|
  data: results/n1000/r1/path/w3/nu0.691.h5, results/n1000/r1/path/w3/nu0.706.h5,
    results/n1000/r1/path/w3/nu0.75.h5, results/n1000/r1/path/w3/nu0.781.h5, results/n1000/r1/path/w3/nu0.812.h5,
    results/n1000/r2/path/w3/nu0.691.h5, results/n1000/r2/path/w3/nu0.706.h5, results/n1000/r2/path/w3/nu0.75.h5,
    results/n1000/r2/path/w3/nu0.781.h5, results/n1000/r2/path/w3/nu0.812.h5, results/n1000/r3/path/w3/nu0.691.h5,
    results/n1000/r3/path/w3/nu0.706.h5, results/n1000/r3/path/w3/nu0.75.h5, results/n1000/r3/path/w3/nu0.781.h5,
    results/n1000/r3/path/w3/nu0.812.h5, results/n1000/r4/path/w3/nu0.691.h5, results/n1000/r4/path/w3/nu0.706.h5,
    results/n1000/r4/path/w3/nu0.75.h5, results/n1000/r4/path/w3/nu0.781.h5, results/n1000/r4/path/w3/nu0.812.h5
    (160 rows)
  condition_number: 1
  iterations: 0
  parameters:
    a_II:
      value: 1.060792280600812
      standard_error: 0.029296502569117127
      n_points: 160
      dof: 159
      r_squared: 0.6259627200097517
      reduced_chi2: 0.00013148567555841187
      flag: ok
- calibration: ours
  name: first_anisotropy_modulus_magnitude
  equation: Eq. (A_1) with F_dev = Fsgn sqrt(2 J2)
  data: results/n1000/r1/path/w3/nu0.691.h5, results/n1000/r1/path/w3/nu0.706.h5,
    results/n1000/r1/path/w3/nu0.75.h5, results/n1000/r1/path/w3/nu0.781.h5, results/n1000/r1/path/w3/nu0.812.h5,
    results/n1000/r2/path/w3/nu0.691.h5, results/n1000/r2/path/w3/nu0.706.h5, results/n1000/r2/path/w3/nu0.75.h5,
    results/n1000/r2/path/w3/nu0.781.h5, results/n1000/r2/path/w3/nu0.812.h5, results/n1000/r3/path/w3/nu0.691.h5,
    results/n1000/r3/path/w3/nu0.706.h5, results/n1000/r3/path/w3/nu0.75.h5, results/n1000/r3/path/w3/nu0.781.h5,
    results/n1000/r3/path/w3/nu0.812.h5, results/n1000/r4/path/w3/nu0.691.h5, results/n1000/r4/path/w3/nu0.706.h5,
    results/n1000/r4/path/w3/nu0.75.h5, results/n1000/r4/path/w3/nu0.781.h5, results/n1000/r4/path/w3/nu0.812.h5
    (160 rows)
  condition_number: 1
  iterations: 0
  parameters:
    a_I:
      value: 0.7480248972725145
      standard_error: 0.028347652013660903
      n_points: 160
      dof: 159
      r_squared: 0.4462725383917996
      reduced_chi2: 0.00017859389824918115
      flag: ok
- calibration: ours
  name: second_anisotropy_modulus_magnitude
  equation: Eq. (A_2) with F_dev = Fsgn sqrt(2 J2)
  data: results/n1000/r1/path/w3/nu0.691.h5, results/n1000/r1/path/w3/nu0.706.h5,
    results/n1000/r1/path/w3/nu0.75.h5, results/n1000/r1/path/w3/nu0.781.h5, results/n1000/r1/path/w3/nu0.812.h5,
    results/n1000/r2/path/w3/nu0.691.h5, results/n1000/r2/path/w3/nu0.706.h5, results/n1000/r2/path/w3/nu0.75.h5,
    results/n1000/r2/path/w3/nu0.781.h5, results/n1000/r2/path/w3/nu0.812.h5, results/n1000/r3/path/w3/nu0.691.h5,
    results/n1000/r3/path/w3/nu0.706.h5, results/n1000/r3/path/w3/nu0.75.h5, results/n1000/r3/path/w3/nu0.781.h5,
    results/n1000/r3/path/w3/nu0.812.h5, results/n1000/r4/path/w3/nu0.691.h5, results/n1000/r4/path/w3/nu0.706.h5,
    results/n1000/r4/path/w3/nu0.75.h5, results/n1000/r4/path/w3/nu0.781.h5, results/n1000/r4/path/w3/nu0.812.h5
    (160 rows)
  condition_number: 1
  iterations: 0
  parameters:
    a_II:
      value: 0.8584400731432836
      standard_error: 0.02890187533806523
      n_points: 160
      dof: 159
      r_squared: 0.47189421341933235
      reduced_chi2: 0.0001856455220631375
      flag: ok
- calibration: ours
  name: octahedral_shear_modulus
  equation: Eq. (G) with (G/B)_ini from Eq. (iso_GB); F_v^min = 4.2915 held (the jamming
    fabric)
  data: results/n1000/r1/path/w3/nu0.691.h5, results/n1000/r1/path/w3/nu0.706.h5,
    results/n1000/r1/path/w3/nu0.75.h5, results/n1000/r1/path/w3/nu0.781.h5, results/n1000/r1/path/w3/nu0.812.h5,
    results/n1000/r2/path/w3/nu0.691.h5, results/n1000/r2/path/w3/nu0.706.h5, results/n1000/r2/path/w3/nu0.75.h5,
    results/n1000/r2/path/w3/nu0.781.h5, results/n1000/r2/path/w3/nu0.812.h5, results/n1000/r3/path/w3/nu0.691.h5,
    results/n1000/r3/path/w3/nu0.706.h5, results/n1000/r3/path/w3/nu0.75.h5, results/n1000/r3/path/w3/nu0.781.h5,
    results/n1000/r3/path/w3/nu0.812.h5, results/n1000/r4/path/w3/nu0.691.h5, results/n1000/r4/path/w3/nu0.706.h5,
    results/n1000/r4/path/w3/nu0.75.h5, results/n1000/r4/path/w3/nu0.781.h5, results/n1000/r4/path/w3/nu0.812.h5
    (160 rows)
  condition_number: 28.486552851007165
  iterations: 6
  parameters:
    ratio_max:
      value: 0.4817405115838309
      standard_error: 0.018520754225213553
      n_points: 160
      dof: 157
      r_squared: 0.37573954183964353
      reduced_chi2: 0.00564262207806704
      flag: ok
    fabric_scale:
      value: 1.6436872109092648
      standard_error: 0.16531225165720526
      n_points: 160
      dof: 157
      r_squared: 0.37573954183964353
      reduced_chi2: 0.00564262207806704
      flag: ok
    g_I:
      value: 153.1062508388351
      standard_error: 31.871135893548377
      n_points: 160
      dof: 157
      r_squared: 0.37573954183964353
      reduced_chi2: 0.00564262207806704
      flag: ok
- calibration: ours
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n1000/r1/shear/w3/nu0.691/series.h5, results/n1000/r2/shear/w3/nu0.691/series.h5,
    results/n1000/r3/shear/w3/nu0.691/series.h5, results/n1000/r4/shear/w3/nu0.691/series.h5
    (mean of 4 series), 115 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.6910000000000001
  condition_number: 10.687647386123178
  iterations: 9
  parameters:
    s_dev_max:
      value: 0.16504995719285098
      standard_error: 0.001986259053301943
      n_points: 115
      dof: 112
      r_squared: 0.8799010416597842
      reduced_chi2: 0.0001923589500785177
      flag: ok
    s_dev_initial:
      value: 0.007336037830286225
      standard_error: 0.006576435264600893
      n_points: 115
      dof: 112
      r_squared: 0.8799010416597842
      reduced_chi2: 0.0001923589500785177
      flag: ok
    beta_s:
      value: 67.90242316984988
      standard_error: 5.159155136961027
      n_points: 115
      dof: 112
      r_squared: 0.8799010416597842
      reduced_chi2: 0.0001923589500785177
      flag: ok
- calibration: ours
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n1000/r1/shear/w3/nu0.691/series.h5, results/n1000/r2/shear/w3/nu0.691/series.h5,
    results/n1000/r3/shear/w3/nu0.691/series.h5, results/n1000/r4/shear/w3/nu0.691/series.h5
    (mean of 4 series), 115 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.6910000000000001
  condition_number: 31.778476534261223
  iterations: 6
  parameters:
    F_dev_max:
      value: 0.13900642807419308
      standard_error: 0.0031221553384634714
      n_points: 115
      dof: 112
      r_squared: 0.8814693477447103
      reduced_chi2: 0.00012734330204972592
      flag: ok
    F_dev_initial:
      value: 0.022644217176617836
      standard_error: 0.004296275844094594
      n_points: 115
      dof: 112
      r_squared: 0.8814693477447103
      reduced_chi2: 0.00012734330204972592
      flag: ok
    beta_F:
      value: 34.97050917628884
      standard_error: 3.4143712370166157
      n_points: 115
      dof: 112
      r_squared: 0.8814693477447103
      reduced_chi2: 0.00012734330204972592
      flag: ok
- calibration: ours
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n1000/r1/shear/w3/nu0.706/series.h5, results/n1000/r2/shear/w3/nu0.706/series.h5,
    results/n1000/r3/shear/w3/nu0.706/series.h5, results/n1000/r4/shear/w3/nu0.706/series.h5
    (mean of 4 series), 115 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.7059999999999998
  condition_number: 18.18579907002075
  iterations: 11
  parameters:
    s_dev_max:
      value: 0.16442843273406887
      standard_error: 0.002566499176936051
      n_points: 115
      dof: 112
      r_squared: 0.8878701492746243
      reduced_chi2: 0.00016798028028086436
      flag: ok
    s_dev_initial:
      value: 0.024527809397804735
      standard_error: 0.005254432301610931
      n_points: 115
      dof: 112
      r_squared: 0.8878701492746243
      reduced_chi2: 0.00016798028028086436
      flag: ok
    beta_s:
      value: 45.95714536768352
      standard_error: 3.794650860865197
      n_points: 115
      dof: 112
      r_squared: 0.8878701492746243
      reduced_chi2: 0.00016798028028086436
      flag: ok
- calibration: ours
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n1000/r1/shear/w3/nu0.706/series.h5, results/n1000/r2/shear/w3/nu0.706/series.h5,
    results/n1000/r3/shear/w3/nu0.706/series.h5, results/n1000/r4/shear/w3/nu0.706/series.h5
    (mean of 4 series), 115 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.7059999999999998
  condition_number: 19.76353291297876
  iterations: 14
  parameters:
    F_dev_max:
      value: 0.12836852222199985
      standard_error: 0.001996504416907707
      n_points: 115
      dof: 112
      r_squared: 0.8890389809362469
      reduced_chi2: 9.196103526265416e-05
      flag: ok
    F_dev_initial:
      value: 0.024844717444346506
      standard_error: 0.0038329922040016545
      n_points: 115
      dof: 112
      r_squared: 0.8890389809362469
      reduced_chi2: 9.196103526265416e-05
      flag: ok
    beta_F:
      value: 43.89495238235617
      standard_error: 3.675607677195401
      n_points: 115
      dof: 112
      r_squared: 0.8890389809362469
      reduced_chi2: 9.196103526265416e-05
      flag: ok
- calibration: ours
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n1000/r1/shear/w3/nu0.75/series.h5, results/n1000/r2/shear/w3/nu0.75/series.h5,
    results/n1000/r3/shear/w3/nu0.75/series.h5, results/n1000/r4/shear/w3/nu0.75/series.h5
    (mean of 4 series), 115 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.7499999999999999
  condition_number: 10.8566743868834
  iterations: 10
  parameters:
    s_dev_max:
      value: 0.12032109255295254
      standard_error: 0.0016393913506750116
      n_points: 115
      dof: 112
      r_squared: 0.8498396443151646
      reduced_chi2: 0.00012115273819924737
      flag: ok
    s_dev_initial:
      value: 0.014739875904041608
      standard_error: 0.004852212522449576
      n_points: 115
      dof: 112
      r_squared: 0.8498396443151646
      reduced_chi2: 0.00012115273819924737
      flag: ok
    beta_s:
      value: 64.05737750809988
      standard_error: 5.64081014885125
      n_points: 115
      dof: 112
      r_squared: 0.8498396443151646
      reduced_chi2: 0.00012115273819924737
      flag: ok
- calibration: ours
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n1000/r1/shear/w3/nu0.75/series.h5, results/n1000/r2/shear/w3/nu0.75/series.h5,
    results/n1000/r3/shear/w3/nu0.75/series.h5, results/n1000/r4/shear/w3/nu0.75/series.h5
    (mean of 4 series), 115 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.7499999999999999
  condition_number: 12.00873866538855
  iterations: 9
  parameters:
    F_dev_max:
      value: 0.08404664424085666
      standard_error: 0.0008704289350655116
      n_points: 115
      dof: 112
      r_squared: 0.8695383123094567
      reduced_chi2: 3.0521273689794706e-05
      flag: ok
    F_dev_initial:
      value: 0.02751802653107597
      standard_error: 0.0023727921055559467
      n_points: 115
      dof: 112
      r_squared: 0.8695383123094567
      reduced_chi2: 3.0521273689794706e-05
      flag: ok
    beta_F:
      value: 59.198220026143495
      standard_error: 4.897155251548177
      n_points: 115
      dof: 112
      r_squared: 0.8695383123094567
      reduced_chi2: 3.0521273689794706e-05
      flag: ok
- calibration: ours
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n1000/r1/shear/w3/nu0.781/series.h5, results/n1000/r2/shear/w3/nu0.781/series.h5,
    results/n1000/r3/shear/w3/nu0.781/series.h5, results/n1000/r4/shear/w3/nu0.781/series.h5
    (mean of 4 series), 116 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.7809999999999998
  condition_number: 18.856217681254336
  iterations: 9
  parameters:
    s_dev_max:
      value: 0.10761186921380297
      standard_error: 0.0011322648989864931
      n_points: 116
      dof: 113
      r_squared: 0.9331141020531307
      reduced_chi2: 2.988356457979402e-05
      flag: ok
    s_dev_initial:
      value: 0.031478259526202305
      standard_error: 0.0020696582827842403
      n_points: 116
      dof: 113
      r_squared: 0.9331141020531307
      reduced_chi2: 2.988356457979402e-05
      flag: ok
    beta_s:
      value: 43.63978389425379
      standard_error: 2.764880486239843
      n_points: 116
      dof: 113
      r_squared: 0.9331141020531307
      reduced_chi2: 2.988356457979402e-05
      flag: ok
- calibration: ours
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n1000/r1/shear/w3/nu0.781/series.h5, results/n1000/r2/shear/w3/nu0.781/series.h5,
    results/n1000/r3/shear/w3/nu0.781/series.h5, results/n1000/r4/shear/w3/nu0.781/series.h5
    (mean of 4 series), 116 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.7809999999999998
  condition_number: 16.68580868394158
  iterations: 8
  parameters:
    F_dev_max:
      value: 0.06848407977034167
      standard_error: 0.0010851092658635015
      n_points: 116
      dof: 113
      r_squared: 0.839478029769832
      reduced_chi2: 3.1664820176430915e-05
      flag: ok
    F_dev_initial:
      value: 0.020153240801780655
      standard_error: 0.002170202915338695
      n_points: 116
      dof: 113
      r_squared: 0.839478029769832
      reduced_chi2: 3.1664820176430915e-05
      flag: ok
    beta_F:
      value: 46.64011243492179
      standard_error: 4.693005580150492
      n_points: 116
      dof: 113
      r_squared: 0.839478029769832
      reduced_chi2: 3.1664820176430915e-05
      flag: ok
- calibration: ours
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n1000/r1/shear/w3/nu0.812/series.h5, results/n1000/r2/shear/w3/nu0.812/series.h5,
    results/n1000/r3/shear/w3/nu0.812/series.h5, results/n1000/r4/shear/w3/nu0.812/series.h5
    (mean of 4 series), 115 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.8119999999999999
  condition_number: 19.687309290197287
  iterations: 8
  parameters:
    s_dev_max:
      value: 0.10800152498920482
      standard_error: 0.0011465307585133582
      n_points: 115
      dof: 112
      r_squared: 0.946089727954149
      reduced_chi2: 3.038934760155065e-05
      flag: ok
    s_dev_initial:
      value: 0.020013331991593074
      standard_error: 0.0021987543581553914
      n_points: 115
      dof: 112
      r_squared: 0.946089727954149
      reduced_chi2: 3.038934760155065e-05
      flag: ok
    beta_s:
      value: 43.939781410193994
      standard_error: 2.4854896363973564
      n_points: 115
      dof: 112
      r_squared: 0.946089727954149
      reduced_chi2: 3.038934760155065e-05
      flag: ok
- calibration: ours
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n1000/r1/shear/w3/nu0.812/series.h5, results/n1000/r2/shear/w3/nu0.812/series.h5,
    results/n1000/r3/shear/w3/nu0.812/series.h5, results/n1000/r4/shear/w3/nu0.812/series.h5
    (mean of 4 series), 115 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.8119999999999999
  condition_number: 22.041620928392412
  iterations: 6
  parameters:
    F_dev_max:
      value: 0.05646294504004905
      standard_error: 0.0012950551773549931
      n_points: 115
      dof: 112
      r_squared: 0.7970388486233881
      reduced_chi2: 3.3806448885107756e-05
      flag: ok
    F_dev_initial:
      value: 0.01283362994918456
      standard_error: 0.0022782141642520948
      n_points: 115
      dof: 112
      r_squared: 0.7970388486233881
      reduced_chi2: 3.3806448885107756e-05
      flag: ok
    beta_F:
      value: 41.40816018070662
      standard_error: 5.090311283593755
      n_points: 115
      dof: 112
      r_squared: 0.7970388486233881
      reduced_chi2: 3.3806448885107756e-05
      flag: ok
- calibration: ours
  name: s_dev_max_vs_volume_fraction
  equation: q = q_c exp(-b (nu/nu_c - 1))
  data: per-series fits above, nu_c = 0.663937
  condition_number: 12.169877763656059
  iterations: 5
  parameters:
    s_dev_max_at_jamming:
      value: 0.18768211155338443
      standard_error: 0.010915142527111767
      n_points: 5
      dof: 3
      r_squared: 0.9241663423069152
      reduced_chi2: 8.708604991746788e-05
      flag: ok
    s_dev_max_decay:
      value: 2.867721978718983
      standard_error: 0.4863291227869605
      n_points: 5
      dof: 3
      r_squared: 0.9241663423069152
      reduced_chi2: 8.708604991746788e-05
      flag: ok
- calibration: ours
  name: F_dev_max_vs_volume_fraction
  equation: q = q_c exp(-b (nu/nu_c - 1))
  data: per-series fits above, nu_c = 0.663937
  condition_number: 11.160502219441817
  iterations: 4
  parameters:
    F_dev_max_at_jamming:
      value: 0.1740383726301162
      standard_error: 0.005011362943748703
      n_points: 5
      dof: 3
      r_squared: 0.9928936371729964
      reduced_chi2: 1.2691547093748633e-05
      flag: ok
    F_dev_max_decay:
      value: 5.255450800424583
      standard_error: 0.2849807928823588
      n_points: 5
      dof: 3
      r_squared: 0.9928936371729964
      reduced_chi2: 1.2691547093748633e-05
      flag: ok
- calibration: ours
  name: beta_F_vs_volume_fraction
  equation: q = q_c exp(-b (nu/nu_c - 1))
  data: per-series fits above, nu_c = 0.663937
  condition_number: 17.028583134170947
  iterations: 7
  parameters:
    beta_F_at_jamming:
      value: 41.837689942823985
      standard_error: 9.017415876471805
      n_points: 5
      dof: 3
      r_squared: 0.06129802869144252
      reduced_chi2: 99.73560192472588
      flag: ok
    beta_F_decay:
      value: -0.6084149471344927
      standard_error: 1.448885912757287
      n_points: 5
      dof: 3
      r_squared: 0.06129802869144252
      reduced_chi2: 99.73560192472588
      flag: ok
- calibration: free
  name: isotropic_fabric_scale
  equation: Eq. (Fveqn)
  data: 'results/n1000/mean/compress/w3/unloading.h5 (branch: unloading), 171 rows
    used, 27 left out (not jammed: P* <= 0, C* = 0 or phi_r = 1), 8 left out (not
    in equilibrium: E_kin/E_el > 0.01)'
  condition_number: 1
  iterations: 0
  parameters:
    g3:
      value: 1.2443951260614698
      standard_error: 0.0007727849791930174
      n_points: 171
      dof: 170
      r_squared: 0.9978815610580171
      reduced_chi2: 0.0037831808804729486
      flag: ok
- calibration: free
  name: compression_branch
  equation: P* = p0 F_v/(g3 nu_c) x (1 - gamma_p x) (integral of Eq. (B)); C* = C0
    + C1 (nu/nu_c - 1)^alpha; phi_r = phi_c exp(-phi_v (nu/nu_c - 1))
  data: 'results/n1000/mean/compress/w3/unloading.h5 (branch: unloading), 171 rows
    used, 27 left out (not jammed: P* <= 0, C* = 0 or phi_r = 1), 8 left out (not
    in equilibrium: E_kin/E_el > 0.01)'
  condition_number: 1004.3753269237538
  iterations: 6
  parameters:
    p0:
      value: 0.04177889435743167
      standard_error: 3.0060440827663307e-05
      n_points: 513
      dof: 505
      r_squared: 0.9999856418852745
      reduced_chi2: 3.3101251863654153
      flag: ok
    gamma_p:
      value: 0.018312486475823633
      standard_error: 0.004551020116449011
      n_points: 513
      dof: 505
      r_squared: 0.9999856418852745
      reduced_chi2: 3.3101251863654153
      flag: ok
    nu_c:
      value: 0.6639369181199529
      standard_error: 9.321961523453705e-06
      n_points: 513
      dof: 505
      r_squared: 0.9999856418852745
      reduced_chi2: 3.3101251863654153
      flag: ok
    C0:
      value: 5.889449540513172
      standard_error: 0.020215541046317204
      n_points: 513
      dof: 505
      r_squared: 0.9999856418852745
      reduced_chi2: 3.3101251863654153
      flag: ok
    C1:
      value: 8.209337024156916
      standard_error: 0.039316402455471695
      n_points: 513
      dof: 505
      r_squared: 0.9999856418852745
      reduced_chi2: 3.3101251863654153
      flag: ok
    alpha:
      value: 0.5579238451659622
      standard_error: 0.005923765443083344
      n_points: 513
      dof: 505
      r_squared: 0.9999856418852745
      reduced_chi2: 3.3101251863654153
      flag: ok
    phi_c:
      value: 0.11803878031227413
      standard_error: 0.0032541653647999323
      n_points: 513
      dof: 505
      r_squared: 0.9999856418852745
      reduced_chi2: 3.3101251863654153
      flag: ok
    phi_v:
      value: 14.575112006812795
      standard_error: 0.20581707536820595
      n_points: 513
      dof: 505
      r_squared: 0.9999856418852745
      reduced_chi2: 3.3101251863654153
      flag: ok
- calibration: free
  name: bulk_modulus
  equation: Eq. (B)
  data: results/n1000/r1/path/w3/nu0.691.h5, results/n1000/r1/path/w3/nu0.706.h5,
    results/n1000/r1/path/w3/nu0.75.h5, results/n1000/r1/path/w3/nu0.781.h5, results/n1000/r1/path/w3/nu0.812.h5,
    results/n1000/r2/path/w3/nu0.691.h5, results/n1000/r2/path/w3/nu0.706.h5, results/n1000/r2/path/w3/nu0.75.h5,
    results/n1000/r2/path/w3/nu0.781.h5, results/n1000/r2/path/w3/nu0.812.h5, results/n1000/r3/path/w3/nu0.691.h5,
    results/n1000/r3/path/w3/nu0.706.h5, results/n1000/r3/path/w3/nu0.75.h5, results/n1000/r3/path/w3/nu0.781.h5,
    results/n1000/r3/path/w3/nu0.812.h5, results/n1000/r4/path/w3/nu0.691.h5, results/n1000/r4/path/w3/nu0.706.h5,
    results/n1000/r4/path/w3/nu0.75.h5, results/n1000/r4/path/w3/nu0.781.h5, results/n1000/r4/path/w3/nu0.812.h5
    (160 rows)
  condition_number: 1677.3217275598224
  iterations: 4
  parameters:
    p0:
      value: 0.0440536165857478
      standard_error: 0.0015375869267816968
      n_points: 160
      dof: 157
      r_squared: 0.9886825381701356
      reduced_chi2: 0.0001464161917158005
      flag: ok
    gamma_p:
      value: 0.2032893675384818
      standard_error: 0.056543361571417594
      n_points: 160
      dof: 157
      r_squared: 0.9886825381701356
      reduced_chi2: 0.0001464161917158005
      flag: ok
    nu_c:
      value: 0.6638558469858159
      standard_error: 0.004866186044346966
      n_points: 160
      dof: 157
      r_squared: 0.9886825381701356
      reduced_chi2: 0.0001464161917158005
      flag: ok
- calibration: free
  name: first_anisotropy_modulus
  equation: Eq. (A_1) with F_dev = Fsgn sqrt(2 J2)
  data: results/n1000/r1/path/w3/nu0.691.h5, results/n1000/r1/path/w3/nu0.706.h5,
    results/n1000/r1/path/w3/nu0.75.h5, results/n1000/r1/path/w3/nu0.781.h5, results/n1000/r1/path/w3/nu0.812.h5,
    results/n1000/r2/path/w3/nu0.691.h5, results/n1000/r2/path/w3/nu0.706.h5, results/n1000/r2/path/w3/nu0.75.h5,
    results/n1000/r2/path/w3/nu0.781.h5, results/n1000/r2/path/w3/nu0.812.h5, results/n1000/r3/path/w3/nu0.691.h5,
    results/n1000/r3/path/w3/nu0.706.h5, results/n1000/r3/path/w3/nu0.75.h5, results/n1000/r3/path/w3/nu0.781.h5,
    results/n1000/r3/path/w3/nu0.812.h5, results/n1000/r4/path/w3/nu0.691.h5, results/n1000/r4/path/w3/nu0.706.h5,
    results/n1000/r4/path/w3/nu0.75.h5, results/n1000/r4/path/w3/nu0.781.h5, results/n1000/r4/path/w3/nu0.812.h5
    (160 rows)
  condition_number: 1
  iterations: 0
  parameters:
    a_I:
      value: 0.7480248972725145
      standard_error: 0.028347652013660903
      n_points: 160
      dof: 159
      r_squared: 0.4462725383917996
      reduced_chi2: 0.00017859389824918115
      flag: ok
- calibration: free
  name: second_anisotropy_modulus
  equation: Eq. (A_2) with F_dev = Fsgn sqrt(2 J2)
  data: results/n1000/r1/path/w3/nu0.691.h5, results/n1000/r1/path/w3/nu0.706.h5,
    results/n1000/r1/path/w3/nu0.75.h5, results/n1000/r1/path/w3/nu0.781.h5, results/n1000/r1/path/w3/nu0.812.h5,
    results/n1000/r2/path/w3/nu0.691.h5, results/n1000/r2/path/w3/nu0.706.h5, results/n1000/r2/path/w3/nu0.75.h5,
    results/n1000/r2/path/w3/nu0.781.h5, results/n1000/r2/path/w3/nu0.812.h5, results/n1000/r3/path/w3/nu0.691.h5,
    results/n1000/r3/path/w3/nu0.706.h5, results/n1000/r3/path/w3/nu0.75.h5, results/n1000/r3/path/w3/nu0.781.h5,
    results/n1000/r3/path/w3/nu0.812.h5, results/n1000/r4/path/w3/nu0.691.h5, results/n1000/r4/path/w3/nu0.706.h5,
    results/n1000/r4/path/w3/nu0.75.h5, results/n1000/r4/path/w3/nu0.781.h5, results/n1000/r4/path/w3/nu0.812.h5
    (160 rows)
  condition_number: 1
  iterations: 0
  parameters:
    a_II:
      value: 0.8584400731432836
      standard_error: 0.02890187533806523
      n_points: 160
      dof: 159
      r_squared: 0.47189421341933235
      reduced_chi2: 0.0001856455220631375
      flag: ok
- calibration: free
  name: octahedral_shear_modulus
  equation: Eq. (G) with (G/B)_ini from Eq. (iso_GB)
  data: results/n1000/r1/path/w3/nu0.691.h5, results/n1000/r1/path/w3/nu0.706.h5,
    results/n1000/r1/path/w3/nu0.75.h5, results/n1000/r1/path/w3/nu0.781.h5, results/n1000/r1/path/w3/nu0.812.h5,
    results/n1000/r2/path/w3/nu0.691.h5, results/n1000/r2/path/w3/nu0.706.h5, results/n1000/r2/path/w3/nu0.75.h5,
    results/n1000/r2/path/w3/nu0.781.h5, results/n1000/r2/path/w3/nu0.812.h5, results/n1000/r3/path/w3/nu0.691.h5,
    results/n1000/r3/path/w3/nu0.706.h5, results/n1000/r3/path/w3/nu0.75.h5, results/n1000/r3/path/w3/nu0.781.h5,
    results/n1000/r3/path/w3/nu0.812.h5, results/n1000/r4/path/w3/nu0.691.h5, results/n1000/r4/path/w3/nu0.706.h5,
    results/n1000/r4/path/w3/nu0.75.h5, results/n1000/r4/path/w3/nu0.781.h5, results/n1000/r4/path/w3/nu0.812.h5
    (160 rows)
  condition_number: 236.2313065262945
  iterations: 7
  parameters:
    ratio_max:
      value: 0.4753418548960344
      standard_error: 0.020323115625423032
      n_points: 160
      dof: 156
      r_squared: 0.3827707317365282
      reduced_chi2: 0.005614831176680437
      flag: ok
    fabric_min:
      value: 4.887202043939329
      standard_error: 0.37230909606905355
      n_points: 160
      dof: 156
      r_squared: 0.3827707317365282
      reduced_chi2: 0.005614831176680437
      flag: ok
    fabric_scale:
      value: 1.1046734835893146
      standard_error: 0.3786728921754159
      n_points: 160
      dof: 156
      r_squared: 0.3827707317365282
      reduced_chi2: 0.005614831176680437
      flag: ok
    g_I:
      value: 142.8278333912426
      standard_error: 28.807097452990334
      n_points: 160
      dof: 156
      r_squared: 0.3827707317365282
      reduced_chi2: 0.005614831176680437
      flag: ok
- calibration: free
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
  data: results/n1000/r1/shear/w3/nu0.691/series.h5, 402 of 402 rows
  volume_fraction: 0.6910000000000001
  condition_number: 5.77620055182179
  iterations: 8
  parameters:
    s_dev_max:
      value: 0.14689321752025053
      standard_error: 0.0015865439481508308
      n_points: 402
      dof: 399
      r_squared: 0.1482497457596118
      reduced_chi2: 0.0008889407255202913
      flag: ok
    s_dev_initial:
      value: 0.04749307035525113
      standard_error: 0.01574188291458168
      n_points: 402
      dof: 399
      r_squared: 0.1482497457596118
      reduced_chi2: 0.0008889407255202913
      flag: ok
    beta_s:
      value: 93.69680624617119
      standard_error: 22.57933310809245
      n_points: 402
      dof: 399
      r_squared: 0.1482497457596118
      reduced_chi2: 0.0008889407255202913
      flag: ok
- calibration: free
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
  data: results/n1000/r1/shear/w3/nu0.691/series.h5, 402 of 402 rows
  volume_fraction: 0.6910000000000001
  condition_number: 5.231944282274407
  iterations: 17
  parameters:
    F_dev_max:
      value: 0.11020361720775407
      standard_error: 0.0009722654972742192
      n_points: 402
      dof: 399
      r_squared: 0.3336775470787279
      reduced_chi2: 0.0003500867938749905
      flag: ok
    F_dev_initial:
      value: -0.016907874124685085
      standard_error: 0.011742838873107233
      n_points: 402
      dof: 399
      r_squared: 0.3336775470787279
      reduced_chi2: 0.0003500867938749905
      flag: ok
    beta_F:
      value: 144.75149060539056
      standard_error: 20.590777904688043
      n_points: 402
      dof: 399
      r_squared: 0.3336775470787279
      reduced_chi2: 0.0003500867938749905
      flag: ok
- calibration: free
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
  data: results/n1000/r1/shear/w3/nu0.706/series.h5, 402 of 402 rows
  volume_fraction: 0.7059999999999998
  condition_number: 6.655550709560836
  iterations: 44
  parameters:
    s_dev_max:
      value: 0.15056350399312265
      standard_error: 0.0012037559900685403
      n_points: 402
      dof: 399
      r_squared: 0.4961414974553776
      reduced_chi2: 0.0004455880981915348
      flag: ok
    s_dev_initial:
      value: 0.025045725106498662
      standard_error: 0.008229446775423596
      n_points: 402
      dof: 399
      r_squared: 0.4961414974553776
      reduced_chi2: 0.0004455880981915348
      flag: ok
    beta_s:
      value: 48.43352497294499
      standard_error: 4.941270626700307
      n_points: 402
      dof: 399
      r_squared: 0.4961414974553776
      reduced_chi2: 0.0004455880981915348
      flag: ok
- calibration: free
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
  data: results/n1000/r1/shear/w3/nu0.706/series.h5, 402 of 402 rows
  volume_fraction: 0.7059999999999998
  condition_number: 6.124401285433491
  iterations: 23
  parameters:
    F_dev_max:
      value: 0.11852124995552316
      standard_error: 0.0011416789874238512
      n_points: 402
      dof: 399
      r_squared: 0.34836868715652247
      reduced_chi2: 0.0004314017197105301
      flag: ok
    F_dev_initial:
      value: 0.01627157524862489
      standard_error: 0.009141138457351641
      n_points: 402
      dof: 399
      r_squared: 0.34836868715652247
      reduced_chi2: 0.0004314017197105301
      flag: ok
    beta_F:
      value: 64.48286939850479
      standard_error: 8.903591362970712
      n_points: 402
      dof: 399
      r_squared: 0.34836868715652247
      reduced_chi2: 0.0004314017197105301
      flag: ok
- calibration: free
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
  data: results/n1000/r1/shear/w3/nu0.75/series.h5, 402 of 402 rows
  volume_fraction: 0.7499999999999999
  condition_number: 7.903838172706936
  iterations: 6
  parameters:
    s_dev_max:
      value: 0.11767101417846558
      standard_error: 0.0012422519605139021
      n_points: 402
      dof: 399
      r_squared: 0.3931609016216877
      reduced_chi2: 0.0003874516546269445
      flag: ok
    s_dev_initial:
      value: 0.03901426427548936
      standard_error: 0.006176125075145771
      n_points: 402
      dof: 399
      r_squared: 0.3931609016216877
      reduced_chi2: 0.0003874516546269445
      flag: ok
    beta_s:
      value: 30.297712055351454
      standard_error: 3.8791907022340784
      n_points: 402
      dof: 399
      r_squared: 0.3931609016216877
      reduced_chi2: 0.0003874516546269445
      flag: ok
- calibration: free
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
  data: results/n1000/r1/shear/w3/nu0.75/series.h5, 402 of 402 rows
  volume_fraction: 0.7499999999999999
  condition_number: 4.2967078735658975
  iterations: 6
  parameters:
    F_dev_max:
      value: 0.07271472930888209
      standard_error: 0.001118864498550744
      n_points: 402
      dof: 399
      r_squared: 0.2601541951216574
      reduced_chi2: 0.0004746389060163601
      flag: ok
    F_dev_initial:
      value: -0.060664111089924706
      standard_error: 0.013958572053766116
      n_points: 402
      dof: 399
      r_squared: 0.2601541951216574
      reduced_chi2: 0.0004746389060163601
      flag: ok
    beta_F:
      value: 204.46596673059818
      standard_error: 36.02345812039035
      n_points: 402
      dof: 399
      r_squared: 0.2601541951216574
      reduced_chi2: 0.0004746389060163601
      flag: ok
- calibration: free
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
  data: results/n1000/r1/shear/w3/nu0.781/series.h5, 402 of 402 rows
  volume_fraction: 0.7809999999999998
  condition_number: 7.317270677219441
  iterations: 11
  parameters:
    s_dev_max:
      value: 0.11905418848450784
      standard_error: 0.0013482923541524618
      n_points: 402
      dof: 399
      r_squared: 0.39559585967101973
      reduced_chi2: 0.00048227265627375773
      flag: ok
    s_dev_initial:
      value: 0.028579205154755618
      standard_error: 0.007035381354316581
      n_points: 402
      dof: 399
      r_squared: 0.39559585967101973
      reduced_chi2: 0.00048227265627375773
      flag: ok
    beta_s:
      value: 33.484976805155426
      standard_error: 4.246254062328124
      n_points: 402
      dof: 399
      r_squared: 0.39559585967101973
      reduced_chi2: 0.00048227265627375773
      flag: ok
- calibration: free
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
  data: results/n1000/r1/shear/w3/nu0.781/series.h5, 402 of 402 rows
  volume_fraction: 0.7809999999999998
  condition_number: 4.75570189906188
  iterations: 4
  parameters:
    F_dev_max:
      value: 0.0677809611589262
      standard_error: 0.0007336895554788165
      n_points: 402
      dof: 399
      r_squared: 0.6246504835892464
      reduced_chi2: 0.00019357691053967525
      flag: ok
    F_dev_initial:
      value: -0.07434585551330047
      standard_error: 0.006876183535525123
      n_points: 402
      dof: 399
      r_squared: 0.6246504835892464
      reduced_chi2: 0.00019357691053967525
      flag: ok
    beta_F:
      value: 109.13548128591631
      standard_error: 8.683283731295559
      n_points: 402
      dof: 399
      r_squared: 0.6246504835892464
      reduced_chi2: 0.00019357691053967525
      flag: ok
- calibration: free
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
  data: results/n1000/r1/shear/w3/nu0.812/series.h5, 402 of 402 rows
  volume_fraction: 0.8119999999999999
  condition_number: 7.335349094178719
  iterations: 6
  parameters:
    s_dev_max:
      value: 0.10637930833005842
      standard_error: 0.0009272941811711796
      n_points: 402
      dof: 399
      r_squared: 0.47597112232930616
      reduced_chi2: 0.00023856995355257604
      flag: ok
    s_dev_initial:
      value: 0.02735812437006306
      standard_error: 0.005332342060552605
      n_points: 402
      dof: 399
      r_squared: 0.47597112232930616
      reduced_chi2: 0.00023856995355257604
      flag: ok
    beta_s:
      value: 36.72797279804034
      standard_error: 3.9303925224814176
      n_points: 402
      dof: 399
      r_squared: 0.47597112232930616
      reduced_chi2: 0.00023856995355257604
      flag: ok
- calibration: free
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
  data: results/n1000/r1/shear/w3/nu0.812/series.h5, 402 of 402 rows
  volume_fraction: 0.8119999999999999
  condition_number: 6.51758234460416
  iterations: 16
  parameters:
    F_dev_max:
      value: 0.053689943247826596
      standard_error: 0.0008550538088989367
      n_points: 402
      dof: 399
      r_squared: 0.6292213630170267
      reduced_chi2: 0.00022866071607463863
      flag: ok
    F_dev_initial:
      value: -0.06695499116309303
      standard_error: 0.006026971047826269
      n_points: 402
      dof: 399
      r_squared: 0.6292213630170267
      reduced_chi2: 0.00022866071607463863
      flag: ok
    beta_F:
      value: 51.29274629923363
      standard_error: 3.983568598487724
      n_points: 402
      dof: 399
      r_squared: 0.6292213630170267
      reduced_chi2: 0.00022866071607463863
      flag: ok
- calibration: free
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
  data: results/n1000/r2/shear/w3/nu0.691/series.h5, 402 of 402 rows
  volume_fraction: 0.6910000000000003
  condition_number: 5.502755509870745
  iterations: 6
  parameters:
    s_dev_max:
      value: 0.15155962879775617
      standard_error: 0.001180850724078088
      n_points: 402
      dof: 399
      r_squared: 0.5556460563601928
      reduced_chi2: 0.0004694188066242549
      flag: ok
    s_dev_initial:
      value: -0.011563594465715327
      standard_error: 0.009257060145750999
      n_points: 402
      dof: 399
      r_squared: 0.5556460563601928
      reduced_chi2: 0.0004694188066242549
      flag: ok
    beta_s:
      value: 70.34502806402615
      standard_error: 6.393236925087644
      n_points: 402
      dof: 399
      r_squared: 0.5556460563601928
      reduced_chi2: 0.0004694188066242549
      flag: ok
- calibration: free
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
  data: results/n1000/r2/shear/w3/nu0.691/series.h5, 402 of 402 rows
  volume_fraction: 0.6910000000000003
  condition_number: 6.45322725900666
  iterations: 32
  parameters:
    F_dev_max:
      value: 0.1249241782035575
      standard_error: 0.001306159490715987
      n_points: 402
      dof: 399
      r_squared: 0.451130532996064
      reduced_chi2: 0.0005109534870298939
      flag: ok
    F_dev_initial:
      value: 0.008772916315196083
      standard_error: 0.00813759412725848
      n_points: 402
      dof: 399
      r_squared: 0.451130532996064
      reduced_chi2: 0.0005109534870298939
      flag: ok
    beta_F:
      value: 44.71269568083534
      standard_error: 5.016289181603926
      n_points: 402
      dof: 399
      r_squared: 0.451130532996064
      reduced_chi2: 0.0005109534870298939
      flag: ok
- calibration: free
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
  data: results/n1000/r2/shear/w3/nu0.706/series.h5, 402 of 402 rows
  volume_fraction: 0.7059999999999996
  condition_number: 6.249271637669108
  iterations: 420
  parameters:
    s_dev_max:
      value: 0.14765092189182955
      standard_error: 0.0013576032017663913
      n_points: 402
      dof: 399
      r_squared: 0.4212906921927251
      reduced_chi2: 0.0005722486615145646
      flag: ok
    s_dev_initial:
      value: 0.026357268331738508
      standard_error: 0.009078181035504198
      n_points: 402
      dof: 399
      r_squared: 0.4212906921927251
      reduced_chi2: 0.0005722486615145646
      flag: ok
    beta_s:
      value: 50.09529019597545
      standard_error: 5.960161382203562
      n_points: 402
      dof: 399
      r_squared: 0.4212906921927251
      reduced_chi2: 0.0005722486615145646
      flag: ok
- calibration: free
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
  data: results/n1000/r2/shear/w3/nu0.706/series.h5, 402 of 402 rows
  volume_fraction: 0.7059999999999996
  condition_number: 5.81116337081949
  iterations: 39
  parameters:
    F_dev_max:
      value: 0.1166732569138851
      standard_error: 0.0008912604542229988
      n_points: 402
      dof: 399
      r_squared: 0.5023609118535766
      reduced_chi2: 0.0002605906211481315
      flag: ok
    F_dev_initial:
      value: 0.011983722198615637
      standard_error: 0.006655891341010865
      n_points: 402
      dof: 399
      r_squared: 0.5023609118535766
      reduced_chi2: 0.0002605906211481315
      flag: ok
    beta_F:
      value: 62.081111849480905
      standard_error: 6.268464430083938
      n_points: 402
      dof: 399
      r_squared: 0.5023609118535766
      reduced_chi2: 0.0002605906211481315
      flag: ok
- calibration: free
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
  data: results/n1000/r2/shear/w3/nu0.75/series.h5, 402 of 402 rows
  volume_fraction: 0.75
  condition_number: 6.559826435213369
  iterations: 53
  parameters:
    s_dev_max:
      value: 0.12249619210719098
      standard_error: 0.0013758564981672116
      n_points: 402
      dof: 399
      r_squared: 0.35226564223264556
      reduced_chi2: 0.0005870516698616742
      flag: ok
    s_dev_initial:
      value: 0.014457335784216409
      standard_error: 0.009518453745179194
      n_points: 402
      dof: 399
      r_squared: 0.35226564223264556
      reduced_chi2: 0.0005870516698616742
      flag: ok
    beta_s:
      value: 49.8245098569459
      standard_error: 6.839372265956088
      n_points: 402
      dof: 399
      r_squared: 0.35226564223264556
      reduced_chi2: 0.0005870516698616742
      flag: ok
- calibration: free
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
  data: results/n1000/r2/shear/w3/nu0.75/series.h5, 402 of 402 rows
  volume_fraction: 0.75
  condition_number: 6.412292202775644
  iterations: 166
  parameters:
    F_dev_max:
      value: 0.08383219400724705
      standard_error: 0.001185971322847279
      n_points: 402
      dof: 399
      r_squared: 0.16633713384095739
      reduced_chi2: 0.0004453536928154457
      flag: ok
    F_dev_initial:
      value: 0.02511756961352218
      standard_error: 0.008553221521359997
      n_points: 402
      dof: 399
      r_squared: 0.16633713384095739
      reduced_chi2: 0.0004453536928154457
      flag: ok
    beta_F:
      value: 53.636197447476526
      standard_error: 12.144327927175132
      n_points: 402
      dof: 399
      r_squared: 0.16633713384095739
      reduced_chi2: 0.0004453536928154457
      flag: ok
- calibration: free
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
  data: results/n1000/r2/shear/w3/nu0.781/series.h5, 402 of 402 rows
  volume_fraction: 0.781
  condition_number: 16.695337400667423
  iterations: 8
  parameters:
    s_dev_max:
      value: 0.12493713584543864
      standard_error: 0.0019146249460071946
      n_points: 402
      dof: 399
      r_squared: 0.5793264181606814
      reduced_chi2: 0.00037619800818258905
      flag: ok
    s_dev_initial:
      value: 0.03449837246626688
      standard_error: 0.004446055501746377
      n_points: 402
      dof: 399
      r_squared: 0.5793264181606814
      reduced_chi2: 0.00037619800818258905
      flag: ok
    beta_s:
      value: 14.072757242076566
      standard_error: 1.433723280130034
      n_points: 402
      dof: 399
      r_squared: 0.5793264181606814
      reduced_chi2: 0.00037619800818258905
      flag: ok
- calibration: free
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
  data: results/n1000/r2/shear/w3/nu0.781/series.h5, 402 of 402 rows
  volume_fraction: 0.781
  condition_number: 10.099020284616707
  iterations: 38
  parameters:
    F_dev_max:
      value: 0.07462755579198527
      standard_error: 0.001099753878501145
      n_points: 402
      dof: 399
      r_squared: 0.2807532329130842
      reduced_chi2: 0.000225384553644386
      flag: ok
    F_dev_initial:
      value: 0.033626444727268466
      standard_error: 0.0039950382752333
      n_points: 402
      dof: 399
      r_squared: 0.2807532329130842
      reduced_chi2: 0.000225384553644386
      flag: ok
    beta_F:
      value: 20.99396640515188
      standard_error: 3.6082532909159197
      n_points: 402
      dof: 399
      r_squared: 0.2807532329130842
      reduced_chi2: 0.000225384553644386
      flag: ok
- calibration: free
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
  data: results/n1000/r2/shear/w3/nu0.812/series.h5, 402 of 402 rows
  volume_fraction: 0.812
  condition_number: 6.804589642731587
  iterations: 23
  parameters:
    s_dev_max:
      value: 0.11567262747738917
      standard_error: 0.0009988845391056135
      n_points: 402
      dof: 399
      r_squared: 0.5593855616252763
      reduced_chi2: 0.00030188329048827956
      flag: ok
    s_dev_initial:
      value: 0.00048440250645819324
      standard_error: 0.006655038388038824
      n_points: 402
      dof: 399
      r_squared: 0.5593855616252763
      reduced_chi2: 0.00030188329048827956
      flag: ok
    beta_s:
      value: 46.011853062616495
      standard_error: 4.136539799779424
      n_points: 402
      dof: 399
      r_squared: 0.5593855616252763
      reduced_chi2: 0.00030188329048827956
      flag: ok
- calibration: free
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
  data: results/n1000/r2/shear/w3/nu0.812/series.h5, 402 of 402 rows
  volume_fraction: 0.812
  condition_number: 11.063020351011007
  iterations: 13
  parameters:
    F_dev_max:
      value: 0.05689227909259045
      standard_error: 0.0010041636570702532
      n_points: 402
      dof: 399
      r_squared: 0.20738288087056123
      reduced_chi2: 0.00017419693505237293
      flag: ok
    F_dev_initial:
      value: 0.027612521584306837
      standard_error: 0.003501752057116429
      n_points: 402
      dof: 399
      r_squared: 0.20738288087056123
      reduced_chi2: 0.00017419693505237293
      flag: ok
    beta_F:
      value: 19.634777874352704
      standard_error: 4.169743272451379
      n_points: 402
      dof: 399
      r_squared: 0.20738288087056123
      reduced_chi2: 0.00017419693505237293
      flag: ok
- calibration: free
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
  data: results/n1000/r3/shear/w3/nu0.691/series.h5, 402 of 402 rows
  volume_fraction: 0.6910000000000002
  condition_number: 4.401312052150876
  iterations: 9
  parameters:
    s_dev_max:
      value: 0.15229748047869657
      standard_error: 0.0018610362384154336
      n_points: 402
      dof: 399
      r_squared: 0.3923971792498221
      reduced_chi2: 0.001276033946798339
      flag: ok
    s_dev_initial:
      value: -0.0953063647124074
      standard_error: 0.018987679052432163
      n_points: 402
      dof: 399
      r_squared: 0.3923971792498221
      reduced_chi2: 0.001276033946798339
      flag: ok
    beta_s:
      value: 138.55577347868882
      standard_error: 17.870838218686693
      n_points: 402
      dof: 399
      r_squared: 0.3923971792498221
      reduced_chi2: 0.001276033946798339
      flag: ok
- calibration: free
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
  data: results/n1000/r3/shear/w3/nu0.691/series.h5, 402 of 402 rows
  volume_fraction: 0.6910000000000002
  condition_number: 5.170983154465095
  iterations: 21
  parameters:
    F_dev_max:
      value: 0.11278529602623996
      standard_error: 0.0017293320564955765
      n_points: 402
      dof: 399
      r_squared: 0.2060727975374369
      reduced_chi2: 0.0010398412998807406
      flag: ok
    F_dev_initial:
      value: -0.005879822448772513
      standard_error: 0.014699920316953078
      n_points: 402
      dof: 399
      r_squared: 0.2060727975374369
      reduced_chi2: 0.0010398412998807406
      flag: ok
    beta_F:
      value: 84.85308569498737
      standard_error: 16.976509146387023
      n_points: 402
      dof: 399
      r_squared: 0.2060727975374369
      reduced_chi2: 0.0010398412998807406
      flag: ok
- calibration: free
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
  data: results/n1000/r3/shear/w3/nu0.706/series.h5, 402 of 402 rows
  volume_fraction: 0.706
  condition_number: 5.85122966013587
  iterations: 40
  parameters:
    s_dev_max:
      value: 0.15258269374927302
      standard_error: 0.0014938827853118162
      n_points: 402
      dof: 399
      r_squared: 0.3703313107865943
      reduced_chi2: 0.000744061898269532
      flag: ok
    s_dev_initial:
      value: 0.011807978813510483
      standard_error: 0.011846649533167115
      n_points: 402
      dof: 399
      r_squared: 0.3703313107865943
      reduced_chi2: 0.000744061898269532
      flag: ok
    beta_s:
      value: 66.87829515921992
      standard_error: 8.829668060135756
      n_points: 402
      dof: 399
      r_squared: 0.3703313107865943
      reduced_chi2: 0.000744061898269532
      flag: ok
- calibration: free
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
  data: results/n1000/r3/shear/w3/nu0.706/series.h5, 402 of 402 rows
  volume_fraction: 0.706
  condition_number: 6.009136287171599
  iterations: 430
  parameters:
    F_dev_max:
      value: 0.11383035405222837
      standard_error: 0.0012651962686170588
      n_points: 402
      dof: 399
      r_squared: 0.2542054135586509
      reduced_chi2: 0.0005234679571296505
      flag: ok
    F_dev_initial:
      value: 0.02708249626533878
      standard_error: 0.00959072896572623
      n_points: 402
      dof: 399
      r_squared: 0.2542054135586509
      reduced_chi2: 0.0005234679571296505
      flag: ok
    beta_F:
      value: 61.149205476054824
      standard_error: 10.604259920617574
      n_points: 402
      dof: 399
      r_squared: 0.2542054135586509
      reduced_chi2: 0.0005234679571296505
      flag: ok
- calibration: free
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
  data: results/n1000/r3/shear/w3/nu0.75/series.h5, 402 of 402 rows
  volume_fraction: 0.7499999999999998
  condition_number: 7.473993497092049
  iterations: 4
  parameters:
    s_dev_max:
      value: 0.13788590117047514
      standard_error: 0.0014471632625265123
      n_points: 402
      dof: 399
      r_squared: 0.4391948953535806
      reduced_chi2: 0.0005794831773844292
      flag: ok
    s_dev_initial:
      value: 0.023035742169150435
      standard_error: 0.008396646180763283
      n_points: 402
      dof: 399
      r_squared: 0.4391948953535806
      reduced_chi2: 0.0005794831773844292
      flag: ok
    beta_s:
      value: 36.49138982441124
      standard_error: 4.203104505434879
      n_points: 402
      dof: 399
      r_squared: 0.4391948953535806
      reduced_chi2: 0.0005794831773844292
      flag: ok
- calibration: free
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
  data: results/n1000/r3/shear/w3/nu0.75/series.h5, 402 of 402 rows
  volume_fraction: 0.7499999999999998
  condition_number: 460636369.4568787
  iterations: 500
  parameters:
    F_dev_max:
      value: 22.717101171774118
      standard_error: 8382.196175862076
      n_points: 402
      dof: 399
      r_squared: 0.2726063256085205
      reduced_chi2: 0.0003355463241579525
      flag: not_converged
    F_dev_initial:
      value: 0.07110514552563145
      standard_error: 0.0027251549376051173
      n_points: 402
      dof: 399
      r_squared: 0.2726063256085205
      reduced_chi2: 0.0003355463241579525
      flag: not_converged
    beta_F:
      value: 0.00486244795496036
      standard_error: 1.8013229455234856
      n_points: 402
      dof: 399
      r_squared: 0.2726063256085205
      reduced_chi2: 0.0003355463241579525
      flag: not_converged
- calibration: free
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
  data: results/n1000/r3/shear/w3/nu0.781/series.h5, 402 of 402 rows
  volume_fraction: 0.7809999999999998
  condition_number: 6.4079393373073525
  iterations: 9
  parameters:
    s_dev_max:
      value: 0.1164773126408668
      standard_error: 0.0009003082896954174
      n_points: 402
      dof: 399
      r_squared: 0.43949687475314525
      reduced_chi2: 0.0002517167148296112
      flag: ok
    s_dev_initial:
      value: 0.03212035057675744
      standard_error: 0.0061402447359308445
      n_points: 402
      dof: 399
      r_squared: 0.43949687475314525
      reduced_chi2: 0.0002517167148296112
      flag: ok
    beta_s:
      value: 50.08925006011481
      standard_error: 5.733684214223987
      n_points: 402
      dof: 399
      r_squared: 0.43949687475314525
      reduced_chi2: 0.0002517167148296112
      flag: ok
- calibration: free
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
  data: results/n1000/r3/shear/w3/nu0.781/series.h5, 402 of 402 rows
  volume_fraction: 0.7809999999999998
  condition_number: 8.273067556162802
  iterations: 28
  parameters:
    F_dev_max:
      value: 0.06785995697074584
      standard_error: 0.0009537217906689136
      n_points: 402
      dof: 399
      r_squared: 0.09794927308221746
      reduced_chi2: 0.00021685259617863894
      flag: ok
    F_dev_initial:
      value: 0.0444556740109073
      standard_error: 0.004462980383722755
      n_points: 402
      dof: 399
      r_squared: 0.09794927308221746
      reduced_chi2: 0.00021685259617863894
      flag: ok
    beta_F:
      value: 27.930930986421764
      standard_error: 8.78738870384094
      n_points: 402
      dof: 399
      r_squared: 0.09794927308221746
      reduced_chi2: 0.00021685259617863894
      flag: ok
- calibration: free
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
  data: results/n1000/r3/shear/w3/nu0.812/series.h5, 402 of 402 rows
  volume_fraction: 0.8119999999999995
  condition_number: 6.452980307162951
  iterations: 5
  parameters:
    s_dev_max:
      value: 0.10750626020949268
      standard_error: 0.001335107298803658
      n_points: 402
      dof: 399
      r_squared: 0.2898196825204291
      reduced_chi2: 0.0005557206485846818
      flag: ok
    s_dev_initial:
      value: 0.01618379169063944
      standard_error: 0.009255054365476764
      n_points: 402
      dof: 399
      r_squared: 0.2898196825204291
      reduced_chi2: 0.0005557206485846818
      flag: ok
    beta_s:
      value: 50.747340456967976
      standard_error: 8.045183366374301
      n_points: 402
      dof: 399
      r_squared: 0.2898196825204291
      reduced_chi2: 0.0005557206485846818
      flag: ok
- calibration: free
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
  data: results/n1000/r3/shear/w3/nu0.812/series.h5, 402 of 402 rows
  volume_fraction: 0.8119999999999995
  condition_number: 23270403124.68746
  iterations: 500
  parameters:
    F_dev_max:
      value: 54.260532742448184
      standard_error: 301225.94387681445
      n_points: 402
      dof: 399
      r_squared: 0.07772883630719396
      reduced_chi2: 0.00016946863791355012
      flag: not_converged
    F_dev_initial:
      value: 0.05028887508285476
      standard_error: 0.0019307992391583383
      n_points: 402
      dof: 399
      r_squared: 0.07772883630719396
      reduced_chi2: 0.00016946863791355012
      flag: not_converged
    beta_F:
      value: 0.0006841137625470274
      standard_error: 3.8018182773074805
      n_points: 402
      dof: 399
      r_squared: 0.07772883630719396
      reduced_chi2: 0.00016946863791355012
      flag: not_converged
- calibration: free
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
  data: results/n1000/r4/shear/w3/nu0.691/series.h5, 402 of 402 rows
  volume_fraction: 0.6909999999999998
  condition_number: 5.081304479910482
  iterations: 22
  parameters:
    s_dev_max:
      value: 0.15262870232355594
      standard_error: 0.001157408116324111
      n_points: 402
      dof: 399
      r_squared: 0.36306942477847226
      reduced_chi2: 0.00047561610590969014
      flag: ok
    s_dev_initial:
      value: 0.025491923350158784
      standard_error: 0.010674590630060399
      n_points: 402
      dof: 399
      r_squared: 0.36306942477847226
      reduced_chi2: 0.00047561610590969014
      flag: ok
    beta_s:
      value: 98.2014010392171
      standard_error: 13.267970213311921
      n_points: 402
      dof: 399
      r_squared: 0.36306942477847226
      reduced_chi2: 0.00047561610590969014
      flag: ok
- calibration: free
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
  data: results/n1000/r4/shear/w3/nu0.691/series.h5, 402 of 402 rows
  volume_fraction: 0.6909999999999998
  condition_number: 5.1371626774533015
  iterations: 5
  parameters:
    F_dev_max:
      value: 0.11152339642606121
      standard_error: 0.0010332480205590777
      n_points: 402
      dof: 399
      r_squared: 0.3781754759676135
      reduced_chi2: 0.0003772137317104095
      flag: ok
    F_dev_initial:
      value: -0.003820837255689959
      standard_error: 0.009387865425821809
      n_points: 402
      dof: 399
      r_squared: 0.3781754759676135
      reduced_chi2: 0.0003772137317104095
      flag: ok
    beta_F:
      value: 94.68920952631474
      standard_error: 12.3754309412885
      n_points: 402
      dof: 399
      r_squared: 0.3781754759676135
      reduced_chi2: 0.0003772137317104095
      flag: ok
- calibration: free
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
  data: results/n1000/r4/shear/w3/nu0.706/series.h5, 402 of 402 rows
  volume_fraction: 0.7059999999999997
  condition_number: 5.409728866584543
  iterations: 12
  parameters:
    s_dev_max:
      value: 0.14269045497080987
      standard_error: 0.0015543474648438264
      n_points: 402
      dof: 399
      r_squared: 0.24537626669726864
      reduced_chi2: 0.0008726116036134213
      flag: ok
    s_dev_initial:
      value: -0.0008807062681310945
      standard_error: 0.01644196886270586
      n_points: 402
      dof: 399
      r_squared: 0.24537626669726864
      reduced_chi2: 0.0008726116036134213
      flag: ok
    beta_s:
      value: 112.4120719389137
      standard_error: 19.90849564965941
      n_points: 402
      dof: 399
      r_squared: 0.24537626669726864
      reduced_chi2: 0.0008726116036134213
      flag: ok
- calibration: free
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
  data: results/n1000/r4/shear/w3/nu0.706/series.h5, 402 of 402 rows
  volume_fraction: 0.7059999999999997
  condition_number: 5.999084262041285
  iterations: 211
  parameters:
    F_dev_max:
      value: 0.10329298812541261
      standard_error: 0.0012374824181957556
      n_points: 402
      dof: 399
      r_squared: 0.16726648175581926
      reduced_chi2: 0.0005194447433081968
      flag: ok
    F_dev_initial:
      value: 0.03056861238822015
      standard_error: 0.010654275932175201
      n_points: 402
      dof: 399
      r_squared: 0.16726648175581926
      reduced_chi2: 0.0005194447433081968
      flag: ok
    beta_F:
      value: 72.92829961601068
      standard_error: 16.40534020739951
      n_points: 402
      dof: 399
      r_squared: 0.16726648175581926
      reduced_chi2: 0.0005194447433081968
      flag: ok
- calibration: free
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
  data: results/n1000/r4/shear/w3/nu0.75/series.h5, 402 of 402 rows
  volume_fraction: 0.7500000000000002
  condition_number: 5.396984268769307
  iterations: 40
  parameters:
    s_dev_max:
      value: 0.12305200186011601
      standard_error: 0.0013204673685829592
      n_points: 402
      dof: 399
      r_squared: 0.23814839236418706
      reduced_chi2: 0.0006357786519999166
      flag: ok
    s_dev_initial:
      value: -0.0026969002706097476
      standard_error: 0.014745141195867624
      n_points: 402
      dof: 399
      r_squared: 0.23814839236418706
      reduced_chi2: 0.0006357786519999166
      flag: ok
    beta_s:
      value: 122.6380711643914
      standard_error: 22.09538475691487
      n_points: 402
      dof: 399
      r_squared: 0.23814839236418706
      reduced_chi2: 0.0006357786519999166
      flag: ok
- calibration: free
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
  data: results/n1000/r4/shear/w3/nu0.75/series.h5, 402 of 402 rows
  volume_fraction: 0.7500000000000002
  condition_number: 5.735920228487417
  iterations: 7
  parameters:
    F_dev_max:
      value: 0.07861615512825446
      standard_error: 0.0009882951713542755
      n_points: 402
      dof: 399
      r_squared: 0.04434245384677482
      reduced_chi2: 0.00034499299182002093
      flag: ok
    F_dev_initial:
      value: 0.0467260724369409
      standard_error: 0.009758298562412707
      n_points: 402
      dof: 399
      r_squared: 0.04434245384677482
      reduced_chi2: 0.00034499299182002093
      flag: ok
    beta_F:
      value: 93.854307250057
      standard_error: 43.84720008699259
      n_points: 402
      dof: 399
      r_squared: 0.04434245384677482
      reduced_chi2: 0.00034499299182002093
      flag: ok
- calibration: free
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
  data: results/n1000/r4/shear/w3/nu0.781/series.h5, 402 of 402 rows
  volume_fraction: 0.7810000000000001
  condition_number: 6.669050508146662
  iterations: 5
  parameters:
    s_dev_max:
      value: 0.11267496872493919
      standard_error: 0.0011080307087519491
      n_points: 402
      dof: 399
      r_squared: 0.29604115282892185
      reduced_chi2: 0.0003818852092327526
      flag: ok
    s_dev_initial:
      value: 0.035111470360566714
      standard_error: 0.00782993186364468
      n_points: 402
      dof: 399
      r_squared: 0.29604115282892185
      reduced_chi2: 0.0003818852092327526
      flag: ok
    beta_s:
      value: 50.30163354640983
      standard_error: 7.840593979542862
      n_points: 402
      dof: 399
      r_squared: 0.29604115282892185
      reduced_chi2: 0.0003818852092327526
      flag: ok
- calibration: free
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
  data: results/n1000/r4/shear/w3/nu0.781/series.h5, 402 of 402 rows
  volume_fraction: 0.7810000000000001
  condition_number: 6.178139852625032
  iterations: 12
  parameters:
    F_dev_max:
      value: 0.06792710330177344
      standard_error: 0.0007362527367586759
      n_points: 402
      dof: 399
      r_squared: 0.1453493587098984
      reduced_chi2: 0.00018064590569577977
      flag: ok
    F_dev_initial:
      value: 0.029824309290097197
      standard_error: 0.006078652446407943
      n_points: 402
      dof: 399
      r_squared: 0.1453493587098984
      reduced_chi2: 0.00018064590569577977
      flag: ok
    beta_F:
      value: 66.57818102704715
      standard_error: 16.271339771487792
      n_points: 402
      dof: 399
      r_squared: 0.1453493587098984
      reduced_chi2: 0.00018064590569577977
      flag: ok
- calibration: free
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
  data: results/n1000/r4/shear/w3/nu0.812/series.h5, 402 of 402 rows
  volume_fraction: 0.8120000000000002
  condition_number: 6.358420122873984
  iterations: 8
  parameters:
    s_dev_max:
      value: 0.09415601707591317
      standard_error: 0.0007482796176472939
      n_points: 402
      dof: 399
      r_squared: 0.3260701571219491
      reduced_chi2: 0.00018303411451028366
      flag: ok
    s_dev_initial:
      value: 0.031659699425943585
      standard_error: 0.005918014164930881
      n_points: 402
      dof: 399
      r_squared: 0.3260701571219491
      reduced_chi2: 0.00018303411451028366
      flag: ok
    beta_s:
      value: 60.91361170247641
      standard_error: 8.82706914514274
      n_points: 402
      dof: 399
      r_squared: 0.3260701571219491
      reduced_chi2: 0.00018303411451028366
      flag: ok
- calibration: free
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
  data: results/n1000/r4/shear/w3/nu0.812/series.h5, 402 of 402 rows
  volume_fraction: 0.8120000000000002
  condition_number: 6.383403090512467
  iterations: 159
  parameters:
    F_dev_max:
      value: 0.055359224025421
      standard_error: 0.0006045507958561574
      n_points: 402
      dof: 399
      r_squared: 0.1585982550172349
      reduced_chi2: 0.00011905721246143201
      flag: ok
    F_dev_initial:
      value: 0.024096150026271447
      standard_error: 0.00474186955590493
      n_points: 402
      dof: 399
      r_squared: 0.1585982550172349
      reduced_chi2: 0.00011905721246143201
      flag: ok
    beta_F:
      value: 60.003566308471754
      standard_error: 13.932918352080753
      n_points: 402
      dof: 399
      r_squared: 0.1585982550172349
      reduced_chi2: 0.00011905721246143201
      flag: ok
- calibration: free
  name: s_dev_max_vs_volume_fraction
  equation: q = q_c exp(-b (nu/nu_c - 1))
  data: per-series fits above, nu_c = 0.663856
  condition_number: 12.989671695032753
  iterations: 3
  parameters:
    s_dev_max_at_jamming:
      value: 0.16514308686129503
      standard_error: 0.0034098890519365785
      n_points: 20
      dof: 18
      r_squared: 0.8952607747559872
      reduced_chi2: 3.87811085125832e-05
      flag: ok
    s_dev_max_decay:
      value: 1.9742571695795665
      standard_error: 0.16236789969851106
      n_points: 20
      dof: 18
      r_squared: 0.8952607747559872
      reduced_chi2: 3.87811085125832e-05
      flag: ok
- calibration: free
  name: F_dev_max_vs_volume_fraction
  equation: q = q_c exp(-b (nu/nu_c - 1))
  data: per-series fits above, nu_c = 0.663856
  condition_number: 86992.09300187806
  iterations: 404
  parameters:
    F_dev_max_at_jamming:
      value: 1.0313677420797218e-06
      standard_error: 6.869729137749236e-05
      n_points: 20
      dof: 18
      r_squared: 0.1370757223907163
      reduced_chi2: 151.09667076331976
      flag: ok
    F_dev_max_decay:
      value: -73.46725365136327
      standard_error: 298.53871321736443
      n_points: 20
      dof: 18
      r_squared: 0.1370757223907163
      reduced_chi2: 151.09667076331976
      flag: ok
- calibration: free
  name: beta_F_vs_volume_fraction
  equation: q = q_c exp(-b (nu/nu_c - 1))
  data: per-series fits above, nu_c = 0.663856
  condition_number: 11.769467551039565
  iterations: 8
  parameters:
    beta_F_at_jamming:
      value: 101.79431908297688
      standard_error: 28.661441033547195
      n_points: 20
      dof: 18
      r_squared: 0.12146624275464113
      reduced_chi2: 2169.905336732658
      flag: ok
    beta_F_decay:
      value: 3.519710662664916
      standard_error: 2.4614377979429487
      n_points: 20
      dof: 18
      r_squared: 0.12146624275464113
      reduced_chi2: 2169.905336732658
      flag: ok
notes:
- 'paper: g3 = 1.22 the paper''s (section 4.3, w = 3), not fitted'
realizations:
  count: 4
  seeds:
  - 1
  - 2
  - 3
  - 4
  files:
  - results/n1000/r1/fit/params.yaml
  - results/n1000/r2/fit/params.yaml
  - results/n1000/r3/fit/params.yaml
  - results/n1000/r4/fit/params.yaml
  model:
    compression:
      nu_c:
        pooled: 0.6639369181189618
        standard_error: 0.0005229329526674225
        values:
        - 0.6628037020954664
        - 0.665338037908587
        - 0.6638799672933682
        - 0.6637601687765724
      C0:
        pooled: 5.889449540413183
        standard_error: 0.015307966508026401
        values:
        - 5.9190724303358815
        - 5.960681826675316
        - 5.909061165795539
        - 5.887760145063792
      C1:
        pooled: 8.20933702414137
        standard_error: 0.06837382629809104
        values:
        - 8.302179868720245
        - 8.095723820336358
        - 8.396275327031281
        - 8.156221303381255
      alpha:
        pooled: 0.5579238451495565
        standard_error: 0.0038850683477746803
        values:
        - 0.56761408790058
        - 0.5630912978169803
        - 0.5746693581578816
        - 0.5561819606332474
      phi_c:
        pooled: 0.11803877752606282
        standard_error: 0.010969537411069737
        values:
        - 0.11259386515570775
        - 0.1126203513869899
        - 0.09766372395551796
        - 0.14918074464520228
      phi_v:
        pooled: 14.575111805812439
        standard_error: 0.7099222076631045
        values:
        - 16.075745477047104
        - 14.587307074205013
        - 13.04959011864238
        - 15.970243428315884
      g3:
        pooled: 1.22
        standard_error: 0.0
        values:
        - 1.22
        - 1.22
        - 1.22
        - 1.22
    bulk_modulus:
      p0:
        pooled: 0.041399543108862694
        standard_error: 0.0003461169159734735
        values:
        - 0.04176623199131139
        - 0.04119294000014655
        - 0.04220155445358722
        - 0.04060924327169278
      gamma_p:
        pooled: 0.13855459304179235
        standard_error: 0.021835414626189938
        values:
        - 0.12413594919321524
        - 0.15057726707490982
        - 0.19567289142211686
        - 0.09245606305391552
      nu_c:
        pooled: 0.658
        standard_error: 0.0
        values:
        - 0.658
        - 0.658
        - 0.658
        - 0.658
      g3:
        pooled: 1.22
        standard_error: 0.0
        values:
        - 1.22
        - 1.22
        - 1.22
        - 1.22
      pressure_exponent:
        pooled: 1.0
        standard_error: 0.0
        values:
        - 1.0
        - 1.0
        - 1.0
        - 1.0
    a_I:
      pooled: 0.9299814258482507
      standard_error: 0.014886607007503905
      values:
      - 0.9237198672068625
      - 0.903217969551903
      - 0.9725061441176267
      - 0.9202084985617673
    a_II:
      pooled: 1.060792280600812
      standard_error: 0.015840331831705568
      values:
      - 1.0512762940151998
      - 1.030417985169837
      - 1.1052645656802846
      - 1.05631343621025
    shear_modulus:
      ratio_max:
        pooled: 0.4862570726436226
        standard_error: 0.013665104399710361
        values:
        - 0.47244873367246715
        - 0.5244498219461373
        - 0.46388469981650987
        - 0.49802075142749247
      fabric_min:
        pooled: 4.16974906757026
        standard_error: 0.058052319230885996
        values:
        - 4.21659418429108
        - 4.246108906055062
        - 4.280284408092856
        - 4.021361760243098
      fabric_scale:
        pooled: 1.7764498372603146
        standard_error: 0.19841313020795895
        values:
        - 1.4090369046181062
        - 2.3530048465381146
        - 1.6946703122105398
        - 1.7484343251694832
      g_I:
        pooled: 151.96358166193414
        standard_error: 25.415184167694584
        values:
        - 220.48483276090104
        - 138.5545866141292
        - 98.43021710729957
        - 156.35870820321665
    shear_evolution:
    - volume_fraction: 0.6910000000000001
      s_dev_max:
        pooled: 0.16504995719285098
        standard_error: 0.007316339758551142
        values:
        - 0.17285197094369417
        - 0.15271727181623979
        - 0.18492674916843665
        - 0.15790190753501857
      F_dev_max:
        pooled: 0.13900642807419308
        standard_error: 0.009771096136723676
        values:
        - 0.1190600060117341
        - 0.1249241782035575
        - 0.15904334224743732
        - 0.11747831318392465
      beta_F:
        pooled: 34.97050917628884
        standard_error: 11.59068581301951
        values:
        - 80.49675437577629
        - 44.71269568083534
        - 33.30320003539337
        - 75.91690006326219
    - volume_fraction: 0.7059999999999998
      s_dev_max:
        pooled: 0.16442843273406887
        standard_error: 0.007149739910026889
        values:
        - 0.16800343469506873
        - 0.14765092189182955
        - 0.17539183850858117
        - 0.14732623881794552
      F_dev_max:
        pooled: 0.12836852222199985
        standard_error: 0.006615384664998836
        values:
        - 0.13429291999280205
        - 0.14378283617800122
        - 0.12925006585387022
        - 0.11221646802820105
      beta_F:
        pooled: 43.89495238235617
        standard_error: 5.359675980735167
        values:
        - 43.484670894363724
        - 33.65744391939625
        - 39.403555136544796
        - 58.71357748012467
    - volume_fraction: 0.7499999999999999
      s_dev_max:
        pooled: 0.12032109255295254
        standard_error: 0.006671112231742937
        values:
        - 0.10588878212262684
        - 0.13731939863470877
        - 0.12872343698631264
        - 0.12687846303460118
      F_dev_max:
        pooled: 0.08404664424085666
        standard_error: 5.659607285896021
        values:
        - 0.07334095941882617
        - 0.08383219400724705
        - 22.717101171774118
        - 0.07884779707303051
      beta_F:
        pooled: 59.198220026143495
        standard_error: 42.387214318336156
        values:
        - 200.32769630696035
        - 53.636197447476526
        - 0.00486244795496036
        - 92.99305292717776
    - volume_fraction: 0.7809999999999998
      s_dev_max:
        pooled: 0.10761186921380297
        standard_error: 0.0031597934175623217
        values:
        - 0.11488979916140737
        - 0.12493713584543864
        - 0.11395300042659996
        - 0.1101247421661077
      F_dev_max:
        pooled: 0.06848407977034167
        standard_error: 0.003425434865200093
        values:
        - 0.06445265285029583
        - 0.07462755579198527
        - 0.06785995697074584
        - 0.07976009807209762
      beta_F:
        pooled: 46.64011243492179
        standard_error: 22.67368706068378
        values:
        - 118.52686555446705
        - 20.99396640515188
        - 27.930930986421764
        - 37.69363187881195
    - volume_fraction: 0.8119999999999999
      s_dev_max:
        pooled: 0.10800152498920482
        standard_error: 0.006958425841309699
        values:
        - 0.10374795230127297
        - 0.12786070896171048
        - 0.10853510066685264
        - 0.09493869585568587
      F_dev_max:
        pooled: 0.05646294504004905
        standard_error: 13.549436320844144
        values:
        - 0.07180573188308646
        - 0.04484303218780629
        - 54.260532742448184
        - 0.07173144881480514
      beta_F:
        pooled: 41.40816018070662
        standard_error: 26.471797065140027
        values:
        - 34.69440503871229
        - 120.61608594293112
        - 0.0006841137625470274
        - 21.271191304943386
    s_dev_max_vs_nu:
      at_jamming:
        pooled: 0.1925571091283732
        standard_error: 0.012578338058331648
        values:
        - 0.20220171599130984
        - 0.16011295909799045
        - 0.21770337242920182
        - 0.1805625531504411
      decay:
        pooled: 2.8420788337920726
        standard_error: 0.5121917752093988
        values:
        - 3.245244067019889
        - 1.1025748567052744
        - 3.2975805228873067
        - 2.6685305415934857
      nu_c:
        pooled: 0.658
        standard_error: 0.0
        values:
        - 0.658
        - 0.658
        - 0.658
        - 0.658
    F_dev_max_vs_nu:
      at_jamming:
        pooled: 0.18241238989178757
        standard_error: 0.04064385561963355
        values:
        - 0.15731386909654813
        - 0.1817148430452133
        - 6.985226443082257e-08
        - 0.13517994685228657
      decay:
        pooled: 5.208456605105847
        standard_error: 22.902012755884673
        values:
        - 4.182891589032339
        - 5.226003390461691
        - -87.46404562498327
        - 2.9673172044975606
      nu_c:
        pooled: 0.658
        standard_error: 0.0
        values:
        - 0.658
        - 0.658
        - 0.658
        - 0.658
    beta_F_vs_nu:
      at_jamming:
        pooled: 41.610692476832526
        standard_error: 18.85895138014502
        values:
        - 94.75253513184632
        - 15.447957448893273
        - 60.221467659471294
        - 95.20572177645039
      decay:
        pooled: -0.602974509263403
        standard_error: 3.651590870793475
        values:
        - -0.05787736958894062
        - -7.913268920644004
        - 9.44788031911685
        - 3.927490963684984
      nu_c:
        pooled: 0.658
        standard_error: 0.0
        values:
        - 0.658
        - 0.658
        - 0.658
        - 0.658
